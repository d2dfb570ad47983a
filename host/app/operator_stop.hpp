// coopnav/app/operator_stop.hpp — Ctrl-C (SIGINT) and SIGTERM for the
// simulation commands (`coopnav sim`, `coopnav slam`): the first signal sets a
// flag the run polls (it then ends cleanly and writes what ran); the handler
// is reset by that first signal, so a second Ctrl-C ends the process at once.
// (`coopnav run` takes its signals with sigtimedwait on its main thread; see
// cmd_run.cpp.)
//
// Not real-time code: installed once at start-up. The handler only stores to a
// lock-free atomic (async-signal-safe).
#pragma once

#include <atomic>

namespace coopnav::app {

// Installs the handlers and returns the flag (false until a signal arrives).
// Throws std::runtime_error when sigaction fails.
const std::atomic<bool>& install_operator_stop();

// The same stop as the first Ctrl-C, from a thread (the live view's STOP,
// /operator/stop): sets the flag install_operator_stop() returned.
void request_operator_stop() noexcept;

}  // namespace coopnav::app

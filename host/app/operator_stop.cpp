#include "operator_stop.hpp"

#include <signal.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>
#include <string>

namespace coopnav::app {

namespace {

std::atomic<bool> g_stop{false};
static_assert(std::atomic<bool>::is_always_lock_free, "the signal handler needs a lock-free flag");

extern "C" void on_stop_signal(int) { g_stop.store(true, std::memory_order_relaxed); }

}  // namespace

void request_operator_stop() noexcept { g_stop.store(true, std::memory_order_relaxed); }

const std::atomic<bool>& install_operator_stop() {
  struct sigaction sa {};
  sa.sa_handler = on_stop_signal;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags =
      static_cast<int>(SA_RESETHAND | SA_RESTART);  // the second signal: the default action (the process ends)
  for (const int sig : {SIGINT, SIGTERM}) {
    if (sigaction(sig, &sa, nullptr) != 0) {
      throw std::runtime_error(std::string("cannot install the Ctrl-C handler: ") + std::strerror(errno));
    }
  }
  return g_stop;
}

}  // namespace coopnav::app

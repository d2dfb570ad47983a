// recording.hpp — the end of a `--record FILE.mcap` (coopnav sim, coopnav run):
// the mission's end in /log, the file closed, one line of what it holds.
#pragma once

#include "coopnav/live/mission_recorder.hpp"
#include "coopnav/runner/mission_runner.hpp"

namespace coopnav::app {

// Logs the outcome at end_t_ns (the run's clock), finishes the recording and
// prints "recorded: FILE (...)" on stdout, or why the recording stopped on stderr.
void finish_recording(live::MissionRecorder& recorder, const std::string& path, const runner::RunReport& report,
                      std::int64_t end_t_ns);

}  // namespace coopnav::app

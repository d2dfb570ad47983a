// recording.hpp — the live side of `coopnav sim` and `coopnav run`:
// `--record FILE.mcap` and `--foxglove [ADDR:]PORT` (host/live's feed and
// server): their start, with the start-up errors (a file that cannot be
// written, a port in use), and their end (the mission's end on /log, the file
// closed, one line of what it holds).
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>

#include "coopnav/live/live_server.hpp"
#include "coopnav/live/mission_feed.hpp"
#include "coopnav/runner/mission_runner.hpp"

namespace coopnav::app {

struct LiveView {
  std::unique_ptr<live::LiveServer> server;
  std::unique_ptr<live::MissionFeed> feed;
  std::string record_path;

  // Wires the feed into the runner's options (snapshots, timings, maps).
  void attach(runner::RunOptions& options);
};

// Starts the server (when `listen`) and the feed (when recording or serving).
// Throws std::runtime_error on a port in use or a file that cannot be written.
// `on_stop`: the server thread's /operator/stop (the same path as Ctrl-C).
LiveView start_live_view(live::FeedOptions options, const std::optional<live::ListenAddress>& listen,
                         std::function<void()> on_stop);

// Logs the outcome at end_t_ns (the run's clock), finishes the feed and the
// recording, stops the server; prints "recorded: FILE (...)" and the live
// view's counts on stdout, or why the recording stopped on stderr.
// `summary_json` (may be empty): the run's summary.json, recorded as /run/summary.
void finish_live_view(LiveView& view, const runner::RunReport& report, std::int64_t end_t_ns,
                      const std::string& summary_json);

}  // namespace coopnav::app

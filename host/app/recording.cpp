#include "recording.hpp"

#include <cstdio>
#include <string>
#include <utility>

#include "coopnav/live/operator_page.hpp"

namespace coopnav::app {

void LiveView::attach(runner::RunOptions& options) {
  if (!feed) return;
  live::MissionFeed* f = feed.get();
  auto previous = options.on_snapshot;
  options.on_snapshot = [f, previous](const loop::CycleSnapshot& s) {
    if (previous) previous(s);
    f->push(s, nullptr, nullptr);
  };
  options.on_timing = [f](const runner::CycleTiming& t) { f->push_timing(t.cycle, t.t_ns, t.wall_ns, t.cpu_ns); };
  options.on_map = [f](const loop::MapSnapshot& m) { f->push_map(m); };
}

LiveView start_live_view(live::FeedOptions options, const std::optional<live::ListenAddress>& listen,
                         std::function<void()> on_stop) {
  LiveView v;
  v.record_path = options.record_path;
  if (listen) {
    live::LiveServerOptions so;
    so.listen = *listen;
    so.page_html = std::string(live::operator_page());
    so.on_operator_stop = std::move(on_stop);
    so.on_client_dropped = [](const std::string& why) {
      std::fprintf(stderr, "\ncoopnav: live view: a client was dropped: %s\n", why.c_str());
    };
    v.server = std::make_unique<live::LiveServer>(so, live::server_channels(options));
    options.server = v.server.get();
    std::printf("live view: http://%s:%u/ (Foxglove WebSocket ws://%s:%u, foxglove.websocket.v1)\n",
                listen->address.c_str(), static_cast<unsigned>(v.server->port()), listen->address.c_str(),
                static_cast<unsigned>(v.server->port()));
    std::fflush(stdout);
  }
  if (listen || !options.record_path.empty()) v.feed = std::make_unique<live::MissionFeed>(options);
  return v;
}

void finish_live_view(LiveView& view, const runner::RunReport& report, std::int64_t t_ns,
                      const std::string& summary_json) {
  if (!view.feed) return;
  if (!summary_json.empty()) view.feed->record_summary(t_ns, summary_json);
  if (report.outcome == loop::MissionOutcome::kCompleted) {
    view.feed->log(t_ns, live::LogLevel::kInfo, "mission completed");
  } else {
    view.feed->log(t_ns, live::LogLevel::kError, std::string("mission aborted: ") + loop::to_string(report.abort));
  }
  const live::FeedReport r = view.feed->finish();
  if (view.server) {
    const live::LiveServerStats s = view.server->stats();
    view.server->stop();
    std::printf("live view: %llu clients (%llu dropped), %llu messages sent, %llu dropped; %llu operator stops\n",
                static_cast<unsigned long long>(s.clients_total), static_cast<unsigned long long>(s.clients_dropped),
                static_cast<unsigned long long>(s.messages_sent), static_cast<unsigned long long>(s.messages_dropped),
                static_cast<unsigned long long>(s.operator_stops));
  }
  if (view.record_path.empty()) return;
  if (!r.error.empty()) {
    std::fprintf(stderr, "coopnav: the recording %s is incomplete: %s\n", view.record_path.c_str(), r.error.c_str());
    return;
  }
  std::printf("recorded: %s (%llu cycles, %llu messages in %u chunks, %.1f MB; %llu cycles dropped; %llu images)\n",
              view.record_path.c_str(), static_cast<unsigned long long>(r.snapshots),
              static_cast<unsigned long long>(r.messages), r.chunks, static_cast<double>(r.bytes) * 1e-6,
              static_cast<unsigned long long>(r.snapshots_dropped), static_cast<unsigned long long>(r.images));
}

}  // namespace coopnav::app

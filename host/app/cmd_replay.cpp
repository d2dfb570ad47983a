// coopnav replay FILE.mcap [--foxglove [ADDR:]PORT] [--speed X] [--out DIR] —
// a recording (`--record`) served live again and/or its outputs rebuilt:
// trajectory.csv from /state (which carries each cycle's values exactly),
// summary.json as recorded at the run's end (/run/summary), and the plots
// from the same cycles. docs/live.md, "Replay".
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <limits>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <thread>
#include <vector>

#include "command.hpp"
#include "coopnav/common/file_replace.hpp"
#include "coopnav/ir/ir_codes.hpp"
#include "coopnav/live/live_server.hpp"
#include "coopnav/live/operator_page.hpp"
#include "coopnav/loop/host_loop.hpp"
#include "coopnav/navigation/mission_sequencer.hpp"
#include "coopnav/runner/mission_sample.hpp"
#include "coopnav/runner/trajectory_file.hpp"
#include "coopnav/telemetry/json_reader.hpp"
#include "coopnav/telemetry/mcap_reader.hpp"
#include "coopnav/telemetry/mission_report.hpp"

namespace {

namespace live = coopnav::live;
namespace loop = coopnav::loop;
using coopnav::telemetry::json_in::Value;

constexpr const char* kHelp =
    "usage: coopnav replay FILE.mcap [--foxglove [ADDR:]PORT] [--speed X] [--out DIR]\n"
    "\n"
    "Reads a recording of `coopnav sim` or `coopnav run` (--record FILE.mcap), also one cut\n"
    "short (a killed run: what its closed chunks hold).\n"
    "\n"
    "  --foxglove [ADDR:]PORT  serve it live again (the Foxglove WebSocket protocol and the\n"
    "                 operator page, as --foxglove of sim and run; nothing can be stopped)\n"
    "  --speed X      replay at X times the recorded pace (default 1; 0: as fast as possible)\n"
    "  --out DIR      rebuild trajectory.csv (from /state), summary.json (the recorded\n"
    "                 /run/summary) and the plots (from the same cycles; the ideal path from /map)\n"
    "\n"
    "Exit status: 0 done, 2 bad usage or a file that is not MCAP.\n";

double number(const Value* v) {
  if (v == nullptr || v->type == Value::Type::kNull) return std::numeric_limits<double>::quiet_NaN();
  return v->number;
}

coopnav::Pose2D pose_of(const Value* v) {
  if (v == nullptr || !v->is_object()) return {};
  return {number(v->find("x_m")), number(v->find("y_m")), number(v->find("yaw_rad"))};
}

std::string text(const Value& v, std::string_view key) {
  const Value* f = v.find(key);
  return f != nullptr && f->is_string() ? f->text : "";
}

template <typename Enum, typename Name>
Enum enum_of(const std::string& name, int count, Name name_of, Enum fallback) {
  for (int k = 0; k < count; ++k) {
    if (name == name_of(static_cast<Enum>(k))) return static_cast<Enum>(k);
  }
  return fallback;
}

// One /state message back into the cycle's snapshot (and the truth, when recorded).
bool snapshot_of(const Value& v, loop::CycleSnapshot& s, coopnav::runner::CycleTruth& truth, bool& has_truth) {
  const Value* t = v.find("t_ns");
  if (t == nullptr || !t->is_number()) return false;  // a recording before /state carried the values
  s = {};
  s.t_ns = static_cast<std::int64_t>(t->number);
  s.cycle = static_cast<std::uint64_t>(number(v.find("cycle")));
  s.robot = pose_of(v.find("robot"));
  s.humanoid = pose_of(v.find("humanoid"));
  const auto flag = [&](std::string_view key) {
    const Value* f = v.find(key);
    return f != nullptr && f->boolean;
  };
  s.humanoid_valid = flag("humanoid_valid");
  s.humanoid_filtered = pose_of(v.find("humanoid_filtered"));
  s.humanoid_filtered_valid = flag("humanoid_filtered_valid");
  s.marker_seen_recently = flag("marker_seen_recently");
  s.ir_connected = flag("ir_connected");
  s.pan_rad = number(v.find("pan_rad"));
  s.tilt_rad = number(v.find("tilt_rad"));
  s.landmarks = static_cast<int>(number(v.find("landmarks")));
  s.floor_lines = static_cast<int>(number(v.find("floor_lines")));
  if (const Value* w = v.find("wheel_cmd_rad_s"); w != nullptr) {
    s.left_cmd_rad_s = number(w->find("left"));
    s.right_cmd_rad_s = number(w->find("right"));
  }
  s.phase = enum_of(text(v, "phase"), 5, coopnav::navigation::phase_name, coopnav::navigation::MissionPhase::kStraight);
  s.follower = enum_of(
      text(v, "follower"), 3,
      [](coopnav::navigation::FollowerMode m) {
        return m == coopnav::navigation::FollowerMode::kFollowing       ? "following"
               : m == coopnav::navigation::FollowerMode::kRepositioning ? "repositioning"
                                                                        : "blocked";
      },
      coopnav::navigation::FollowerMode::kFollowing);
  s.command = enum_of(
      text(v, "ir_command"), 5, [](coopnav::ir::HumanoidCommand c) { return coopnav::ir::info(c).name; },
      coopnav::ir::HumanoidCommand::kStop);
  s.outcome = enum_of(
      text(v, "outcome"), 3,
      [](loop::MissionOutcome o) {
        return o == loop::MissionOutcome::kRunning     ? "running"
               : o == loop::MissionOutcome::kCompleted ? "completed"
                                                       : "aborted";
      },
      loop::MissionOutcome::kRunning);
  const std::string abort = text(v, "abort_reason");
  s.abort = abort.empty()
                ? loop::AbortReason::kNone
                : enum_of(
                      abort, 8, [](loop::AbortReason a) { return loop::to_string(a); }, loop::AbortReason::kNone);
  has_truth = false;
  if (const Value* tr = v.find("truth"); tr != nullptr && tr->is_object()) {
    truth = {pose_of(tr->find("robot")), pose_of(tr->find("humanoid"))};
    has_truth = true;
  }
  return true;
}

// The ideal path from the last /map: the "ideal_path" entity's points.
std::vector<coopnav::Pose2D> ideal_path_of(const Value& map) {
  std::vector<coopnav::Pose2D> out;
  const Value* entities = map.find("entities");
  if (entities == nullptr) return out;
  for (const Value& e : entities->items) {
    if (text(e, "id") != "ideal_path") continue;
    const Value* lines = e.find("lines");
    if (lines == nullptr || lines->items.empty()) continue;
    const Value* points = lines->items.front().find("points");
    if (points == nullptr) continue;
    for (const Value& p : points->items) out.push_back({number(p.find("x")), number(p.find("y")), 0.0});
  }
  return out;
}

int run_replay(int argc, char** argv) {
  std::string file, out_dir;
  std::optional<live::ListenAddress> foxglove;
  double speed = 1.0;
  for (int i = 1; i < argc; ++i) {
    const std::string_view a = argv[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= argc) throw std::invalid_argument(std::string(a) + " needs a value (see 'coopnav replay --help')");
      return argv[++i];
    };
    if (a == "--help" || a == "-h") {
      std::fputs(kHelp, stdout);
      return 0;
    } else if (a == "--foxglove") {
      foxglove = live::parse_listen_address(value());
    } else if (a == "--speed") {
      const std::string v = value();
      char* end = nullptr;
      speed = std::strtod(v.c_str(), &end);
      if (end == v.c_str() || *end != '\0' || !(speed >= 0.0) || !std::isfinite(speed))
        throw std::invalid_argument("--speed '" + v + "': expected a number >= 0");
    } else if (a == "--out") {
      out_dir = value();
    } else if (a.starts_with("-")) {
      throw std::invalid_argument("unknown option '" + std::string(a) + "' (see 'coopnav replay --help')");
    } else if (file.empty()) {
      file = a;
    } else {
      throw std::invalid_argument("more than one FILE given (see 'coopnav replay --help')");
    }
  }
  if (file.empty()) throw std::invalid_argument("FILE.mcap is required (see 'coopnav replay --help')");
  const coopnav::telemetry::McapContents mcap = coopnav::telemetry::read_mcap(file);
  std::printf("replay: %s: %zu messages on %zu channels (%s%s)\n", file.c_str(), mcap.messages.size(),
              mcap.channels.size(), mcap.complete ? "complete" : "cut short: ", mcap.stopped.c_str());
  std::map<std::uint16_t, std::size_t> index;  // channel id -> its position (the server's channel index)
  std::map<std::string, std::uint16_t> by_topic;
  for (std::size_t k = 0; k < mcap.channels.size(); ++k) {
    index[mcap.channels[k].id] = k;
    by_topic[mcap.channels[k].topic] = mcap.channels[k].id;
  }

  if (!out_dir.empty()) {
    coopnav::telemetry::create_output_folder(out_dir);
    const auto state = by_topic.find("/state");
    bool with_truth = false;
    std::vector<loop::CycleSnapshot> cycles;
    std::vector<coopnav::runner::CycleTruth> truths;
    std::optional<Value> last_map;
    std::string summary;
    for (const coopnav::telemetry::McapMessage& m : mcap.messages) {
      const std::string& topic = mcap.channel(m.channel_id)->topic;
      if (topic == "/run/summary") summary = m.data;
      if (topic == "/map") last_map = coopnav::telemetry::json_in::parse(m.data);
      if (state == by_topic.end() || m.channel_id != state->second) continue;
      const std::optional<Value> v = coopnav::telemetry::json_in::parse(m.data);
      loop::CycleSnapshot s;
      coopnav::runner::CycleTruth t;
      bool has_truth = false;
      if (!v || !snapshot_of(*v, s, t, has_truth)) continue;
      with_truth |= has_truth;
      cycles.push_back(s);
      truths.push_back(t);
    }
    coopnav::runner::TrajectoryFile trajectory(out_dir + "/trajectory.csv", with_truth);
    coopnav::telemetry::MissionRecord record;
    for (std::size_t k = 0; k < cycles.size(); ++k) {
      const loop::CycleSnapshot& s = cycles[k];
      if (with_truth) {
        trajectory.add(s, &truths[k]);
      } else {
        trajectory.add(s);
      }
      record.samples.push_back(coopnav::runner::mission_sample(s, static_cast<double>(s.t_ns) * 1e-9,
                                                               with_truth ? truths[k].robot : s.robot,
                                                               with_truth ? truths[k].humanoid : s.humanoid));
    }
    trajectory.close();
    if (last_map) record.ideal_path = ideal_path_of(*last_map);
    std::printf("  wrote: %s (%zu rows)", trajectory.path().c_str(), cycles.size());
    if (!summary.empty()) {
      coopnav::replace_file_contents(out_dir + "/summary.json", summary);
      std::printf(" %s/summary.json", out_dir.c_str());
    }
    coopnav::telemetry::write_mission_plots(record, out_dir);
    for (const std::string& f : coopnav::telemetry::mission_plot_files())
      std::printf(" %s/%s", out_dir.c_str(), f.c_str());
    std::printf("\n");
    if (summary.empty())
      std::fprintf(stderr, "coopnav replay: %s has no /run/summary (a run cut short): summary.json not written\n",
                   file.c_str());
  }

  if (foxglove) {
    std::vector<live::ServerChannel> channels;
    for (const coopnav::telemetry::McapChannelInfo& c : mcap.channels)
      channels.push_back({c.topic, c.schema_name, c.schema});
    live::LiveServerOptions so;
    so.listen = *foxglove;
    so.page_html = std::string(live::operator_page());
    live::LiveServer server(so, channels);
    std::printf("live view: http://%s:%u/ (Foxglove WebSocket ws://%s:%u); replaying at %gx\n",
                foxglove->address.c_str(), static_cast<unsigned>(server.port()), foxglove->address.c_str(),
                static_cast<unsigned>(server.port()), speed);
    std::fflush(stdout);
    // A client gets a moment to connect and subscribe before the first message.
    std::this_thread::sleep_for(std::chrono::seconds(2));
    const auto start = std::chrono::steady_clock::now();
    const std::uint64_t t0 = mcap.messages.empty() ? 0 : mcap.messages.front().log_time_ns;
    for (const coopnav::telemetry::McapMessage& m : mcap.messages) {
      if (speed > 0.0 && m.log_time_ns >= t0) {
        std::this_thread::sleep_until(start + std::chrono::nanoseconds(static_cast<std::int64_t>(
                                                  static_cast<double>(m.log_time_ns - t0) / speed)));
      }
      server.publish(index[m.channel_id], m.log_time_ns, m.data);
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(500));
    const live::LiveServerStats s = server.stats();
    server.stop();
    std::printf("live view: %llu clients, %llu messages sent, %llu dropped\n",
                static_cast<unsigned long long>(s.clients_total), static_cast<unsigned long long>(s.messages_sent),
                static_cast<unsigned long long>(s.messages_dropped));
  }
  return 0;
}

int replay_main(int argc, char** argv) {
  try {
    return run_replay(argc, argv);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "coopnav replay: error: %s\n", e.what());
    return 2;
  }
}

const coopnav::app::CommandRegistration kRegistration{
    {"replay", "serve a recording (--record FILE.mcap) live again and rebuild its trajectory.csv, summary.json, plots",
     &replay_main}};

}  // namespace

#include "coopnav/sim/twin.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <memory>
#include <stdexcept>
#include <thread>

#include "coopnav/can/socketcan_open.hpp"
#include "coopnav/common/angles.hpp"
#include "coopnav/navigation/mission_path.hpp"
#include "coopnav/protocol.hpp"
#include "coopnav/rt/periodic_loop.hpp"
#include "coopnav/sim/can_bridge.hpp"
#include "coopnav/sim/world.hpp"
#include "coopnav/telemetry/json_writer.hpp"

namespace coopnav::sim {

namespace {

constexpr std::int64_t kTickNs = static_cast<std::int64_t>(SimWorld::kTickNs);
constexpr std::int64_t kProgressEveryNs = 1'000'000'000;

// truth.csv, written row by row (whole rows; the file is the twin's, not the host's).
class TruthFile {
 public:
  explicit TruthFile(const std::string& path) {
    if (path.empty()) return;
    file_ = std::fopen(path.c_str(), "w");
    if (file_ == nullptr) throw std::runtime_error("cannot write " + path);
    std::string h;
    for (std::string_view c : kTwinTruthColumns) h.append(c).push_back(',');
    h.back() = '\n';
    std::fputs(h.c_str(), file_);
  }
  ~TruthFile() {
    if (file_ != nullptr) std::fclose(file_);
  }
  TruthFile(const TruthFile&) = delete;
  TruthFile& operator=(const TruthFile&) = delete;

  void add(double t_s, double t_mono_s, const SimWorld& w) {
    if (file_ == nullptr) return;
    const coopnav::Pose2D R = w.T_world_robot(), H = w.T_world_humanoid();
    const double v[] = {t_s,
                        t_mono_s,
                        R.x_m,
                        R.y_m,
                        rad_to_deg(wrap_angle(R.yaw_rad)),
                        H.x_m,
                        H.y_m,
                        rad_to_deg(wrap_angle(H.yaw_rad)),
                        static_cast<double>(w.humanoid().active_command()),
                        rad_to_deg(w.pan_rad())};
    char line[512];
    char* p = line;
    for (const double x : v) {
      p = std::to_chars(p, line + sizeof line - 2, x).ptr;
      *p++ = ',';
    }
    p[-1] = '\n';
    std::fwrite(line, 1, static_cast<std::size_t>(p - line), file_);
    std::fflush(file_);
    ++rows_;
  }
  std::uint64_t rows() const noexcept { return rows_; }

 private:
  std::FILE* file_ = nullptr;
  std::uint64_t rows_ = 0;
};

}  // namespace

TwinResult run_twin(const WorldScenario& ws, const loop::HostConfig& config, const TwinOptions& options) {
  SimWorldOptions world_options;
  world_options.irtrans = options.ir == TwinIr::kSim;
  world_options.irtrans_port = config.ir.port;
  SimWorld world(ws, options.seed, world_options);
  if (options.ir == TwinIr::kSim && world.irtrans_port() != config.ir.port) {
    throw std::runtime_error("the IRTrans server could not listen on port " + std::to_string(config.ir.port));
  }
  std::unique_ptr<CanBridge> bridge;
  std::unique_ptr<can::SocketCanPort> listener;  // --boards none: the real pan-tilt board's status
  if (options.boards == TwinBoards::kSim) {
    bridge = std::make_unique<CanBridge>(config.can.interface, world.host_bus_node());
  } else {
    world.wheel_left().set_powered(false);
    world.wheel_right().set_powered(false);
    world.pan_tilt().set_powered(false);
    if (options.follow_head) {
      listener = can::open_socketcan(config.can.interface);
      const CanFilter only_status{proto::PanTiltStatus::kId, CanFrame::kMaxStandardId, false};
      listener->set_filters(&only_status, 1);
    }
  }
  navigation::MissionPath path;
  if (!path.build(ws.world.humanoid.start, ws.world.mission.data(), ws.world.mission.size())) {
    throw std::runtime_error(ws.scenario.source + ": the mission path does not build");
  }
  TruthFile truth(options.truth_csv);

  const auto& kf = world.floor_camera_intrinsics();
  const auto& km = world.marker_camera_intrinsics();
  cv::Mat floor_img(kf.height_px, kf.width_px, CV_8UC1), marker_img(km.height_px, km.width_px, CV_8UC3);

  TwinResult r;
  const rt::MonotonicClock wall;
  const std::int64_t t0 = wall.now_ns();
  std::int64_t next_floor = 0, next_marker = 0, next_truth = 0, next_progress = kProgressEveryNs;
  std::int64_t last_host_ns = -1;  // the last time the host was heard (CAN frame or IR client)
  std::uint64_t can_seen = 0;
  bool marker_stale = false;
  coopnav::Pose2D robot_prev = world.T_world_robot(), humanoid_prev = world.T_world_humanoid();
  for (;;) {
    if (options.stop_requested != nullptr && options.stop_requested->load(std::memory_order_relaxed)) {
      r.end_reason = "stopped (SIGINT/SIGTERM)";
      break;
    }
    const std::int64_t now = wall.now_ns() - t0;
    // The world up to the wall clock, one tick at a time, CAN pumped each tick.
    while (static_cast<std::int64_t>(world.time_ns()) + kTickNs <= now) {
      if (now - static_cast<std::int64_t>(world.time_ns()) > 2 * kTickNs) ++r.late_ticks;
      if (bridge) r.can_from_host += static_cast<std::uint64_t>(std::max(0, bridge->pump_to_bus()));
      world.step_ticks(1);
      if (bridge) r.can_to_host += static_cast<std::uint64_t>(std::max(0, bridge->pump_from_bus()));
      const coopnav::Pose2D R = world.T_world_robot(), H = world.T_world_humanoid();
      r.robot_distance_m += std::hypot(R.x_m - robot_prev.x_m, R.y_m - robot_prev.y_m);
      r.humanoid_walked_m += std::hypot(H.x_m - humanoid_prev.x_m, H.y_m - humanoid_prev.y_m);
      robot_prev = R;
      humanoid_prev = H;
      r.humanoid_max_lateral_deviation_m =
          std::max(r.humanoid_max_lateral_deviation_m, path.project(H.x_m, H.y_m).distance_m);
      // The truth every truth period of world time, also while catching up after a slow render.
      const auto tw = static_cast<std::int64_t>(world.time_ns());
      if (tw >= next_truth) {
        truth.add(static_cast<double>(tw) * 1e-9, static_cast<double>(t0 + tw) * 1e-9, world);
        next_truth += options.truth_period_ns;
      }
    }
    const auto t = static_cast<std::int64_t>(world.time_ns());
    // The real pan-tilt board's head, as it reports it.
    bool head_moved = false;
    if (listener) {
      CanFrame f;
      while (listener->receive(f, 0) == CanStatus::kOk) {
        proto::PanTiltStatus st;
        if (proto::decode(f, st) != proto::DecodeStatus::kOk) continue;
        const double pan = static_cast<double>(st.pan_current_rad), tilt = static_cast<double>(st.tilt_current_rad);
        if (pan != world.pan_rad() || tilt != world.tilt_rad()) {
          world.set_head_angles(pan, tilt);
          head_moved = true;
          ++r.head_updates;
        }
      }
    }
    // Nothing moves without boards and IR: each camera is rendered once and
    // that frame written at the camera's rate (the marker camera again when
    // the real head moved).
    const bool still = options.boards == TwinBoards::kNone && options.ir == TwinIr::kNone;
    if (head_moved) marker_stale = true;
    if (t >= next_floor) {
      if (!still || r.frames_floor == 0) world.render_floor(floor_img);
      if (options.floor_out) options.floor_out(floor_img);
      ++r.frames_floor;
      next_floor = t + config.camera_floor.frame_period_ns;
    }
    if (t >= next_marker) {
      if (!still || r.frames_marker == 0 || marker_stale) world.render_marker(marker_img);
      marker_stale = false;
      if (options.marker_out) options.marker_out(marker_img);
      ++r.frames_marker;
      next_marker = t + config.camera_marker.frame_period_ns;
    }
    // The host: heard while it sends on CAN or holds an IR connection.
    bool heard = world.ir_clients() > 0;
    if (r.can_from_host > can_seen) {
      can_seen = r.can_from_host;
      heard = true;
    }
    if (heard) {
      last_host_ns = t;
    } else if (last_host_ns >= 0 && t - last_host_ns > options.host_gone_after_ns) {
      r.end_reason = "host gone";
      break;
    }
    if (options.progress && now >= next_progress) {
      next_progress = now + kProgressEveryNs;
      options.progress(world.time_s(), r.can_from_host, world.ir_commands_received());
    }
    const std::int64_t wait = static_cast<std::int64_t>(world.time_ns()) + kTickNs - (wall.now_ns() - t0);
    if (wait > 0) std::this_thread::sleep_for(std::chrono::nanoseconds(wait));
  }
  r.duration_s = world.time_s();
  r.ir_commands = world.ir_commands_received();
  r.truth_rows = truth.rows();
  const coopnav::Pose2D H = world.T_world_humanoid();
  const coopnav::Pose2D end = path.end_pose();
  r.humanoid_final_position_error_m = std::hypot(H.x_m - end.x_m, H.y_m - end.y_m);
  r.humanoid_final_heading_error_deg = std::abs(rad_to_deg(wrap_angle(H.yaw_rad - end.yaw_rad)));
  return r;
}

std::string twin_summary_json(const std::string& scenario, std::uint32_t seed, const TwinResult& r) {
  telemetry::JsonWriter j;
  auto n = [](std::uint64_t v) { return static_cast<long long>(v); };
  j.begin_object();
  j.key("command").value("twin");
  j.key("scenario").value(scenario);
  j.key("seed").value(static_cast<long long>(seed));
  j.key("end_reason").value(r.end_reason);
  j.key("duration_s").value(r.duration_s);
  j.key("humanoid_max_lateral_deviation_m").value(r.humanoid_max_lateral_deviation_m);
  j.key("humanoid_final_position_error_m").value(r.humanoid_final_position_error_m);
  j.key("humanoid_final_heading_error_deg").value(r.humanoid_final_heading_error_deg);
  j.key("humanoid_walked_m").value(r.humanoid_walked_m);
  j.key("robot_distance_m").value(r.robot_distance_m);
  j.key("frames").begin_object().key("floor").value(n(r.frames_floor)).key("marker").value(n(r.frames_marker));
  j.end_object();
  j.key("can").begin_object().key("from_host").value(n(r.can_from_host)).key("to_host").value(n(r.can_to_host));
  j.end_object();
  j.key("ir_commands").value(n(r.ir_commands));
  j.key("late_ticks").value(n(r.late_ticks));
  j.key("head_updates").value(n(r.head_updates));
  j.key("truth_rows").value(n(r.truth_rows));
  j.end_object();
  return j.str() + "\n";
}

}  // namespace coopnav::sim

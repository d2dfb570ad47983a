#include "coopnav/sim/mission_run.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <stdexcept>
#include <thread>

#include "coopnav/can/socketcan_open.hpp"
#include "coopnav/common/angles.hpp"
#include "coopnav/ir/ir_link.hpp"
#include "coopnav/loop/floor_observer.hpp"
#include "coopnav/rt/frame_exchange.hpp"
#include "coopnav/rt/periodic_loop.hpp"
#include "coopnav/runner/mission_sample.hpp"
#include "coopnav/runner/run_summary.hpp"
#include "coopnav/sim/can_bridge.hpp"
#include "coopnav/sim/floor_camera.hpp"
#include "coopnav/sim/line_visibility.hpp"
#include "coopnav/sim/locked_can_port.hpp"
#include "coopnav/sim/mission_config.hpp"
#include "coopnav/sim/slam_experiment.hpp"

namespace coopnav::sim {

namespace {

using telemetry::MissionRecord;
using telemetry::MissionSample;

constexpr int kIrWaitTimeoutMs = 2000;  // a command is acknowledged in well under 1 ms on loopback

// Distance from (x, y) to a box's footprint (0 inside it).
double box_distance_m(const BoxObstacle& b, double x_m, double y_m) {
  const double c = std::cos(b.yaw_rad), sn = std::sin(b.yaw_rad);
  const double lx = c * (x_m - b.x_m) + sn * (y_m - b.y_m), ly = -sn * (x_m - b.x_m) + c * (y_m - b.y_m);
  const double ex = std::max(0.0, std::abs(lx) - 0.5 * b.length_m), ey = std::max(0.0, std::abs(ly) - 0.5 * b.width_m);
  return std::hypot(ex, ey);
}

// What the world thread keeps from the loop's snapshots, besides the samples.
class Recorder {
 public:
  Recorder(const navigation::MissionPath& path, std::int64_t marker_period_ns, int every,
           const std::vector<BoxObstacle>& obstacles, double robot_radius_m)
      : path_(path),
        lost_after_ns_(2 * marker_period_ns),
        every_(std::max(1, every)),
        obstacles_(obstacles),
        robot_radius_m_(robot_radius_m) {}

  void add(const loop::CycleSnapshot& s, const SimWorld& world, MissionRecord& record) {
    const double t_s = static_cast<double>(s.t_ns) * 1e-9;
    // Marker loss, outside P_D repositioning (the follower not following).
    if (s.humanoid_valid) {
      last_valid_ns_ = s.t_ns;
      run_s_ = 0.0;
    } else if (s.follower != navigation::FollowerMode::kFollowing) {
      run_s_ = 0.0;
      last_valid_ns_ = s.t_ns;
    } else if (s.t_ns - last_valid_ns_ > lost_after_ns_) {
      const double dt = prev_ns_ >= 0 ? static_cast<double>(s.t_ns - prev_ns_) * 1e-9 : 0.0;
      run_s_ += dt;
      record.summary.marker_lost_total_s += dt;
      record.summary.marker_lost_max_s = std::max(record.summary.marker_lost_max_s, run_s_);
    }
    prev_ns_ = s.t_ns;
    const coopnav::Pose2D R = world.T_world_robot();
    path_meter_.add(s.t_ns, R, runner::manoeuvring(s), runner::humanoid_waiting(s));
    record.summary.path = path_meter_.figures();
    for (const BoxObstacle& b : obstacles_) {
      record.summary.robot_min_obstacle_clearance_m =
          std::min(record.summary.robot_min_obstacle_clearance_m, box_distance_m(b, R.x_m, R.y_m) - robot_radius_m_);
    }
    const coopnav::Pose2D H = world.T_world_humanoid();
    if (s.outcome == loop::MissionOutcome::kRunning) {
      record.summary.humanoid_max_lateral_deviation_m =
          std::max(record.summary.humanoid_max_lateral_deviation_m, path_.project(H.x_m, H.y_m).distance_m);
      if (s.humanoid_valid && s.humanoid_filtered_valid) {
        raw_m_.push_back(std::hypot(s.humanoid.x_m - H.x_m, s.humanoid.y_m - H.y_m));
        raw_deg_.push_back(std::abs(rad_to_deg(wrap_angle(s.humanoid.yaw_rad - H.yaw_rad))));
        filtered_m_.push_back(std::hypot(s.humanoid_filtered.x_m - H.x_m, s.humanoid_filtered.y_m - H.y_m));
        filtered_deg_.push_back(std::abs(rad_to_deg(wrap_angle(s.humanoid_filtered.yaw_rad - H.yaw_rad))));
        const coopnav::Pose2D truth_rel = relative(R, H);
        raw_rel_m_.push_back(distance_m(relative(s.robot, s.humanoid), truth_rel));
        filtered_rel_m_.push_back(distance_m(relative(s.robot, s.humanoid_filtered), truth_rel));
      }
    }
    if (count_++ % static_cast<std::uint64_t>(every_) != 0) return;
    record.samples.push_back(runner::mission_sample(s, t_s, world.T_world_robot(), H));
  }

  // The humanoid_pose_error figures of the cycles seen so far.
  telemetry::HumanoidPoseErrors pose_errors() const {
    telemetry::HumanoidPoseErrors e;
    e.samples = raw_m_.size();
    median_max(raw_m_, e.raw_median_m, e.raw_max_m);
    median_max(filtered_m_, e.filtered_median_m, e.filtered_max_m);
    median_max(raw_deg_, e.raw_median_deg, e.raw_max_deg);
    median_max(filtered_deg_, e.filtered_median_deg, e.filtered_max_deg);
    median_max(raw_rel_m_, e.raw_relative_median_m, e.raw_relative_max_m);
    median_max(filtered_rel_m_, e.filtered_relative_median_m, e.filtered_relative_max_m);
    return e;
  }

 private:
  static void median_max(std::vector<double> v, double& median, double& max) {
    if (v.empty()) return;
    std::sort(v.begin(), v.end());
    median = v[v.size() / 2];
    max = v.back();
  }
  // (x, y) of b in a's frame.
  static coopnav::Pose2D relative(const coopnav::Pose2D& a, const coopnav::Pose2D& b) {
    const double c = std::cos(a.yaw_rad), sn = std::sin(a.yaw_rad), dx = b.x_m - a.x_m, dy = b.y_m - a.y_m;
    return {c * dx + sn * dy, -sn * dx + c * dy, 0.0};
  }
  static double distance_m(const coopnav::Pose2D& a, const coopnav::Pose2D& b) {
    return std::hypot(a.x_m - b.x_m, a.y_m - b.y_m);
  }
  std::vector<double> raw_m_, raw_deg_, filtered_m_, filtered_deg_, raw_rel_m_, filtered_rel_m_;
  const navigation::MissionPath& path_;
  std::int64_t lost_after_ns_;
  int every_;
  std::uint64_t count_ = 0;
  std::int64_t last_valid_ns_ = 0;
  std::int64_t prev_ns_ = -1;
  double run_s_ = 0.0;
  telemetry::PathFigureMeter path_meter_;
  const std::vector<BoxObstacle>& obstacles_;
  double robot_radius_m_;
};

// Renders the cameras when their frames are due. With an age, a frame is
// rendered (exposed) when due and handed to the host age_ns later, stamped
// with its exposure time; age_ns <= both periods, so at most one frame per
// camera waits.
struct FrameSchedule {
  std::int64_t floor_period_ns, marker_period_ns;
  std::int64_t age_ns = 0;
  std::int64_t next_floor_ns = 0, next_marker_ns = 0;
  std::uint64_t floor_rendered = 0, marker_rendered = 0;
  struct Pending {
    cv::Mat image;
    std::int64_t stamp_ns = -1;  // -1: none waiting
  } floor_pending{}, marker_pending{};

  std::int64_t stop_ns = -1, resume_ns = -1;  // no frames in [stop_ns, resume_ns)

  void render_due(SimWorld& world, rt::FrameExchange& floor, rt::FrameExchange& marker) {
    const auto t = static_cast<std::int64_t>(world.time_ns());
    if (stop_ns >= 0 && t >= stop_ns && t < resume_ns) {  // the cameras have stopped delivering
      floor_pending.stamp_ns = marker_pending.stamp_ns = -1;
      return;
    }
    deliver(floor_pending, floor, t);
    deliver(marker_pending, marker, t);
    if (t >= next_floor_ns) {
      world.render_floor(age_ns > 0 ? floor_pending.image : floor.back().image);
      expose(floor_pending, floor, t);
      next_floor_ns = t + floor_period_ns;
      ++floor_rendered;
    }
    if (t >= next_marker_ns) {
      world.render_marker(age_ns > 0 ? marker_pending.image : marker.back().image);
      expose(marker_pending, marker, t);
      next_marker_ns = t + marker_period_ns;
      ++marker_rendered;
    }
  }

 private:
  void expose(Pending& p, rt::FrameExchange& out, std::int64_t t) {
    if (age_ns > 0) {
      p.stamp_ns = t;
    } else {
      out.publish(t);
    }
  }
  void deliver(Pending& p, rt::FrameExchange& out, std::int64_t t) {
    if (p.stamp_ns < 0 || t < p.stamp_ns + age_ns) return;
    p.image.copyTo(out.back().image);
    out.publish(p.stamp_ns);
    p.stamp_ns = -1;
  }
};

// The world beside the loop: stepped to the loop's deadlines (lock-step) or
// kept up with the wall clock (real time), its cameras rendered when due.
class WorldEnvironment final : public runner::Environment {
 public:
  WorldEnvironment(SimWorld& world, CanBridge* bridge, SpinLock& bus_lock, FrameSchedule& frames,
                   rt::FrameExchange& floor, rt::FrameExchange& marker, const MissionRunOptions& options,
                   std::function<void()> progress)
      : world_(world),
        bridge_(bridge),
        bus_lock_(bus_lock),
        frames_(frames),
        floor_(floor),
        marker_(marker),
        options_(options),
        progress_(std::move(progress)) {}

  std::int64_t now_ns() const override { return static_cast<std::int64_t>(world_.time_ns()); }
  bool serve_ir_until(const std::function<bool()>& done, int timeout_ms) override {
    return world_.serve_ir_until(done, timeout_ms);
  }
  void advance_to(std::int64_t deadline_ns) override {
    if (bridge_ != nullptr) bridge_->pump_to_bus();
    world_.step_ticks(static_cast<std::uint64_t>(deadline_ns - now_ns()) / SimWorld::kTickNs);
    if (bridge_ != nullptr) bridge_->pump_from_bus();
    if (options_.on_cycle) options_.on_cycle(world_, world_.time_s());
    frames_.render_due(world_, floor_, marker_);
    progress_();
  }
  void keep_pace(std::int64_t elapsed_ns) override {
    while (now_ns() + static_cast<std::int64_t>(SimWorld::kTickNs) <= elapsed_ns) {
      if (bridge_ != nullptr) bridge_->pump_to_bus();
      {
        SpinLockGuard g(bus_lock_);
        world_.step_ticks(1);
      }
      if (bridge_ != nullptr) bridge_->pump_from_bus();
    }
    if (options_.on_cycle) options_.on_cycle(world_, world_.time_s());
    {
      SpinLockGuard g(bus_lock_);
      frames_.render_due(world_, floor_, marker_);
    }
    progress_();
    // Until the next tick is due.
    const std::int64_t wait_ns = now_ns() + static_cast<std::int64_t>(SimWorld::kTickNs) - elapsed_ns;
    if (wait_ns > 0) std::this_thread::sleep_for(std::chrono::nanoseconds(wait_ns));
  }

 private:
  SimWorld& world_;
  CanBridge* bridge_;
  SpinLock& bus_lock_;
  FrameSchedule& frames_;
  rt::FrameExchange& floor_;
  rt::FrameExchange& marker_;
  const MissionRunOptions& options_;
  std::function<void()> progress_;
};

void fill_map_figures(const loop::HostLoop& host, const WorldScenario& ws, MissionRecord& record) {
  // The filter works in the world frame (it starts at the known start pose).
  std::vector<estimation::Line2D> estimated;
  for (int i = 0; i < host.slam().landmark_count(); ++i) estimated.push_back(host.slam().landmark(i));
  ExperimentResult r;
  evaluate_map(estimated, {0.0, 0.0, 0.0}, ws.scenario.floor.lines, r);
  // Which lines came into view: the floor camera's pinhole part at the recorded true poses.
  const CameraFloorSpec& cam = ws.scenario.camera_floor;
  LineVisibility visibility(floor_camera_intrinsics(cam), floor_camera_mount(cam.mount), ws.scenario.floor.lines,
                            loop::default_hough_votes(cam.width_px, cam.height_px));
  for (const telemetry::MissionSample& m : record.samples) visibility.add_pose(m.robot_true);
  count_observed_lines(visibility.in_view(), r);
  record.summary.map = map_figures(r, host.slam().counters());
  record.summary.map.landmarks = host.slam().landmark_count();
  record.summary.max_rho_error_m = 0.0;
  record.summary.max_alpha_error_deg = 0.0;
  for (const LandmarkResult& l : r.landmarks) {
    telemetry::LineComparison c;
    c.true_rho_m = l.truth_world.rho_m;
    c.true_alpha_rad = l.truth_world.alpha_rad;
    c.found = l.found;
    if (l.found) {
      c.estimate_rho_m = l.estimate_world.rho_m;
      c.estimate_alpha_rad = l.estimate_world.alpha_rad;
      record.summary.max_rho_error_m = std::max(record.summary.max_rho_error_m, l.rho_error_m);
      record.summary.max_alpha_error_deg = std::max(record.summary.max_alpha_error_deg, rad_to_deg(l.alpha_error_rad));
    }
    record.lines.push_back(c);
  }
  if (!std::isfinite(r.max_rho_error_m)) {  // no line found: as the map figures (null)
    record.summary.max_rho_error_m = r.max_rho_error_m;
    record.summary.max_alpha_error_deg = rad_to_deg(r.max_alpha_error_rad);
  }
  record.summary.landmarks = host.slam().landmark_count();
}

}  // namespace

MissionRun run_mission(const WorldScenario& ws, const loop::HostConfig& base, const MissionRunOptions& options) {
  SimWorld world(ws, options.seed);
  const std::uint16_t ir_port = options.ir_port_override != 0 ? options.ir_port_override : world.irtrans_port();
  const loop::HostConfig config = mission_host_config(ws, base, ir_port);

  // CAN: the world's in-process bus, or SocketCAN with a bridge in the world.
  std::unique_ptr<can::SocketCanPort> host_socket;
  std::unique_ptr<CanBridge> bridge;
  SpinLock bus_lock;
  LockedCanPort locked_host(world.host_bus_node(), bus_lock);
  CanPort* host_port = &world.host_bus_node();
  if (!options.can_interface.empty()) {
    host_socket = can::open_socketcan(options.can_interface);
    bridge = std::make_unique<CanBridge>(options.can_interface, world.host_bus_node());
    host_port = host_socket.get();
  } else if (options.realtime) {
    host_port = &locked_host;
  }

  const CameraIntrinsics& kf = config.camera_floor.intrinsics;
  const CameraIntrinsics& km = config.camera_marker.intrinsics;
  rt::FrameExchange floor_frames(kf.height_px, kf.width_px, CV_8UC1);
  rt::FrameExchange marker_frames(km.height_px, km.width_px, CV_8UC3);
  floor_frames.set_tap(options.floor_tap);
  marker_frames.set_tap(options.marker_tap);

  // The real IR client; in lock-step it runs stepped: repeats, backoff and
  // reconnects on the loop's clock (service_at between cycles).
  ir::IrLinkConfig ir_config;
  ir_config.host = config.ir.host;
  ir_config.port = config.ir.port;
  ir_config.repeat_period_ns = config.ir.repeat_period_ns;
  ir_config.stepped = !options.realtime;
  ir::IrLink ir_link(ir_config);
  {
    // start() waits for the server's answer to its first `stop`: serve meanwhile.
    std::exception_ptr failure;
    std::thread starter([&] {
      try {
        ir_link.start();
      } catch (...) {
        failure = std::current_exception();
      }
    });
    world.wait_ir_commands(1, kIrWaitTimeoutMs);
    starter.join();
    if (failure) std::rethrow_exception(failure);
  }

  runner::MissionRunner mission(config, {*host_port, floor_frames, marker_frames, ir_link});
  const loop::HostLoop& host = mission.host();
  MissionRun result;
  MissionRecord& record = result;
  record.summary.scenario = options.scenario_name;
  record.summary.seed = options.seed;
  for (std::size_t i = 0; i <= host.path().leg_count(); ++i)
    record.ideal_path.push_back(host.path().pose_at_leg_start(i));
  const std::int64_t period_ns = config.loop.period_ns;
  record.samples.reserve(static_cast<std::size_t>(config.mission.timeout_ns / period_ns / options.record_every_cycles) +
                         16);
  record.summary.robot_min_obstacle_clearance_m = std::numeric_limits<double>::infinity();
  Recorder recorder(host.path(), config.camera_marker.frame_period_ns, options.record_every_cycles, ws.world.obstacles,
                    config.navigation.follower.robot_radius_m);
  FrameSchedule frames{config.camera_floor.frame_period_ns, config.camera_marker.frame_period_ns};
  if (options.frame_age_ns < 0 || options.frame_age_ns > std::min(frames.floor_period_ns, frames.marker_period_ns)) {
    throw std::invalid_argument("frame age must be in [0, the shorter camera frame period]");
  }
  frames.age_ns = options.frame_age_ns;
  if (options.frames_stop_s >= 0.0) {
    frames.stop_ns = static_cast<std::int64_t>(options.frames_stop_s * 1e9);
    frames.resume_ns = static_cast<std::int64_t>(options.frames_resume_s * 1e9);
  }

  double next_progress_s = 0.0;
  auto report_progress = [&] {
    if (!options.progress || world.time_s() < next_progress_s) return;
    next_progress_s = world.time_s() + 1.0;
    const coopnav::Pose2D H = world.T_world_humanoid();
    options.progress({world.time_s(), host.path().project(H.x_m, H.y_m).progress_m, host.path().length_m(),
                      navigation::phase_name(mission.last_snapshot().phase)});
  };
  WorldEnvironment environment(world, bridge.get(), bus_lock, frames, floor_frames, marker_frames, options,
                               report_progress);
  runner::RunOptions run_options;
  run_options.lock_step = !options.realtime;
  run_options.stop_requested = options.stop_requested;
  run_options.trajectory = options.trajectory;
  if (options.trajectory != nullptr) {
    run_options.truth = [&world] { return runner::CycleTruth{world.T_world_robot(), world.T_world_humanoid()}; };
  }
  run_options.on_snapshot = [&](const loop::CycleSnapshot& s) {
    recorder.add(s, world, record);
    if (options.on_snapshot) options.on_snapshot(s, {world.T_world_robot(), world.T_world_humanoid()});
  };
  run_options.on_loop_thread = options.on_loop_thread;
  run_options.on_timing = options.on_timing;
  run_options.on_map = options.on_map;
  result.report = mission.run(environment, run_options);

  telemetry::MissionSummary& s = record.summary;
  const runner::RunReport& r = result.report;
  s.mission_completed = r.outcome == loop::MissionOutcome::kCompleted;
  s.abort_reason = r.outcome == loop::MissionOutcome::kAborted ? loop::to_string(r.abort) : "";
  const coopnav::Pose2D H = world.T_world_humanoid();
  const coopnav::Pose2D end = host.path().end_pose();
  s.humanoid_final_position_error_m = std::hypot(H.x_m - end.x_m, H.y_m - end.y_m);
  s.humanoid_final_heading_error_deg = std::abs(rad_to_deg(wrap_angle(H.yaw_rad - end.yaw_rad)));
  s.humanoid_pose_error = recorder.pose_errors();
  s.ir_commands_sent = r.ir.commands_sent;
  s.duration_s = world.time_s();
  fill_map_figures(host, ws, record);
  s.loop = r.timing;

  runner::CameraReport floor_report, marker_report;
  floor_report.capture.frames_published = frames.floor_rendered;
  floor_report.frames_overwritten = floor_frames.frames_overwritten();
  marker_report.capture.frames_published = frames.marker_rendered;
  marker_report.frames_overwritten = marker_frames.frames_overwritten();
  result.summary_json = runner::summary_json({"sim", options.config_name, r, host, floor_report, marker_report,
                                              options.trajectory != nullptr ? options.trajectory->rows() : 0, &s});
  return result;
}

}  // namespace coopnav::sim

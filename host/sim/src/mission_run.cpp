#include "coopnav/sim/mission_run.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <ctime>
#include <memory>
#include <stdexcept>
#include <thread>

#include "coopnav/can/socketcan_open.hpp"
#include "coopnav/common/angles.hpp"
#include "coopnav/ir/ir_link.hpp"
#include "coopnav/loop/frame_exchange.hpp"
#include "coopnav/loop/host_loop.hpp"
#include "coopnav/loop/ir_channel.hpp"
#include "coopnav/rt/periodic_loop.hpp"
#include "coopnav/rt/rt_setup.hpp"
#include "coopnav/sim/can_bridge.hpp"
#include "coopnav/sim/locked_can_port.hpp"
#include "coopnav/sim/lockstep_clock.hpp"
#include "coopnav/sim/mission_config.hpp"
#include "coopnav/sim/slam_experiment.hpp"

namespace coopnav::sim {

namespace {

using telemetry::MissionRecord;
using telemetry::MissionSample;

constexpr int kIrWaitTimeoutMs = 2000;  // a command is acknowledged in well under 1 ms on loopback

// What the world thread keeps from the loop's snapshots, besides the samples.
class Recorder {
 public:
  Recorder(const navigation::MissionPath& path, std::int64_t marker_period_ns, int every)
      : path_(path), lost_after_ns_(2 * marker_period_ns), every_(std::max(1, every)) {}

  void add(const loop::CycleSnapshot& s, const SimWorld& world, MissionRecord& record) {
    const double t_s = static_cast<double>(s.t_ns) * 1e-9;
    // Marker loss, outside P_D repositioning (the follower not following).
    if (s.humanoid_valid) {
      last_valid_ns_ = s.t_ns;
      seen_ = true;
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
    last_ = s;
    const coopnav::Pose2D H = world.T_world_humanoid();
    if (s.outcome == loop::MissionOutcome::kRunning) {
      record.summary.humanoid_max_lateral_deviation_m =
          std::max(record.summary.humanoid_max_lateral_deviation_m, path_.project(H.x_m, H.y_m).distance_m);
    }
    if (count_++ % static_cast<std::uint64_t>(every_) != 0) return;
    MissionSample m;
    m.t_s = t_s;
    m.robot_true = world.T_world_robot();
    m.robot_estimate = s.robot;
    m.humanoid_true = H;
    m.humanoid_estimate = s.humanoid;
    m.humanoid_estimate_valid = s.humanoid_valid;
    m.pan_rad = s.pan_rad;
    m.humanoid_command = static_cast<int>(s.command);
    m.follower_mode = static_cast<int>(s.follower);
    m.mission_phase = static_cast<int>(s.phase);
    m.landmarks = s.landmarks;
    record.samples.push_back(m);
  }
  const loop::CycleSnapshot& last() const noexcept { return last_; }
  bool seen() const noexcept { return seen_; }

 private:
  const navigation::MissionPath& path_;
  std::int64_t lost_after_ns_;
  int every_;
  std::uint64_t count_ = 0;
  std::int64_t last_valid_ns_ = 0;
  std::int64_t prev_ns_ = -1;
  double run_s_ = 0.0;
  bool seen_ = false;
  loop::CycleSnapshot last_{};
};

// Renders the cameras when their frames are due.
struct FrameSchedule {
  std::int64_t floor_period_ns, marker_period_ns;
  std::int64_t next_floor_ns = 0, next_marker_ns = 0;

  void render_due(SimWorld& world, loop::FrameExchange& floor, loop::FrameExchange& marker) {
    const auto t = static_cast<std::int64_t>(world.time_ns());
    if (t >= next_floor_ns) {
      world.render_floor(floor.back().image);
      floor.publish(t);
      next_floor_ns = t + floor_period_ns;
    }
    if (t >= next_marker_ns) {
      world.render_marker(marker.back().image);
      marker.publish(t);
      next_marker_ns = t + marker_period_ns;
    }
  }
};

void fill_map_figures(const loop::HostLoop& host, const WorldScenario& ws, MissionRecord& record) {
  // The filter works in the world frame (it starts at the known start pose).
  std::vector<estimation::Line2D> estimated;
  for (int i = 0; i < host.slam().landmark_count(); ++i) estimated.push_back(host.slam().landmark(i));
  ExperimentResult r;
  evaluate_map(estimated, {0.0, 0.0, 0.0}, ws.scenario.floor.lines, r);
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
  record.summary.landmarks = host.slam().landmark_count();
}

// CPU time of the calling thread (the loop thread's cost without preemption).
std::int64_t thread_cpu_ns() noexcept {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<std::int64_t>(ts.tv_sec) * 1'000'000'000 + ts.tv_nsec;
}

void fill_timing(const rt::LoopStats& stats, const rt::LatencyHistogram& wall_exec,
                 const rt::LatencyHistogram& cpu_exec, std::int64_t period_ns, MissionRecord& record) {
  telemetry::LoopTiming& t = record.summary.loop;
  t.exec_cpu_p50_us = static_cast<double>(cpu_exec.percentile_ns(0.50)) * 1e-3;
  t.exec_cpu_p99_us = static_cast<double>(cpu_exec.percentile_ns(0.99)) * 1e-3;
  t.exec_cpu_max_us = static_cast<double>(cpu_exec.max_ns()) * 1e-3;
  t.period_ms = static_cast<double>(period_ns) * 1e-6;
  t.exec_p50_us = static_cast<double>(wall_exec.percentile_ns(0.50)) * 1e-3;
  t.exec_p99_us = static_cast<double>(wall_exec.percentile_ns(0.99)) * 1e-3;
  t.exec_p999_us = static_cast<double>(wall_exec.percentile_ns(0.999)) * 1e-3;
  t.exec_max_us = static_cast<double>(wall_exec.max_ns()) * 1e-3;
  t.exec_mean_us = wall_exec.mean_ns() * 1e-3;
  t.wakeup_p99_us = static_cast<double>(stats.wakeup_latency.percentile_ns(0.99)) * 1e-3;
  t.wakeup_max_us = static_cast<double>(stats.wakeup_latency.max_ns()) * 1e-3;
  t.cycles = stats.cycles;
  t.overruns = stats.overruns;
  t.missed_cycles = stats.missed_cycles;
}

}  // namespace

MissionRecord run_mission(const WorldScenario& ws, const loop::HostConfig& base, const MissionRunOptions& options) {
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
  loop::FrameExchange floor_frames(kf.height_px, kf.width_px, CV_8UC1);
  loop::FrameExchange marker_frames(km.height_px, km.width_px, CV_8UC3);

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
  loop::IrLinkChannel ir_channel(ir_link);

  loop::HostLoop host(config, {*host_port, floor_frames, marker_frames, ir_channel});
  MissionRecord record;
  record.summary.scenario = options.scenario_name;
  record.summary.seed = options.seed;
  for (std::size_t i = 0; i <= host.path().leg_count(); ++i)
    record.ideal_path.push_back(host.path().pose_at_leg_start(i));
  const std::int64_t period_ns = config.loop.period_ns;
  record.samples.reserve(static_cast<std::size_t>(config.mission.timeout_ns / period_ns / options.record_every_cycles) +
                         16);
  Recorder recorder(host.path(), config.camera_marker.frame_period_ns, options.record_every_cycles);
  FrameSchedule frames{config.camera_floor.frame_period_ns, config.camera_marker.frame_period_ns};

  rt::LatencyHistogram wall_exec;
  rt::LatencyHistogram cpu_exec;
  std::uint64_t wall_over_period = 0;
  std::atomic<bool> loop_done{false};
  rt::LoopStats stats;
  double next_progress_s = 0.0;
  auto drain_telemetry = [&] {
    loop::CycleSnapshot s;
    while (host.telemetry().pop(s)) recorder.add(s, world, record);
  };
  // HostLoop::request_stop() is idempotent: passing the flag on every cycle is harmless.
  auto poll_operator_stop = [&] {
    if (options.stop_requested != nullptr && options.stop_requested->load(std::memory_order_relaxed))
      host.request_stop();
  };
  auto report_progress = [&] {
    if (!options.progress || world.time_s() < next_progress_s) return;
    next_progress_s = world.time_s() + 1.0;
    const coopnav::Pose2D H = world.T_world_humanoid();
    options.progress({world.time_s(), host.path().project(H.x_m, H.y_m).progress_m, host.path().length_m(),
                      navigation::phase_name(recorder.last().phase)});
  };
  // Lock-step: the cycle's IR command takes effect now, at the cycle's time.
  bool ir_link_stalled = false;
  auto serve_ir_at = [&](std::int64_t t_ns) {
    if (ir_link_stalled) return;
    ir_link.service_at(t_ns);
    if (!world.serve_ir_until([&] { return ir_link.service_done(); }, kIrWaitTimeoutMs)) {
      ir_link_stalled = true;  // never on loopback; the run goes on without IR
    }
  };

  if (!options.realtime) {
    // Lock-step: the world thread is this one; the loop runs on its own thread.
    LockStepClock clock;
    std::thread loop_thread([&] {
      rt::PeriodicLoop<LockStepClock> executive(clock, period_ns);
      rt::MonotonicClock wall;
      executive.run([&](std::uint64_t index, std::int64_t deadline) {
        if (options.on_loop_thread) options.on_loop_thread(index);
        const std::int64_t c0 = thread_cpu_ns();
        const std::int64_t t0 = wall.now_ns();
        const rt::CycleResult r = host.cycle(index, deadline);
        const std::int64_t dt = wall.now_ns() - t0;
        cpu_exec.add(thread_cpu_ns() - c0);
        wall_exec.add(dt);
        if (dt > period_ns) ++wall_over_period;
        return r;
      });
      if (options.on_loop_thread) options.on_loop_thread(kLoopThreadEnded);
      stats = executive.stats();
      loop_done.store(true, std::memory_order_release);
      clock.finish();
    });
    std::int64_t deadline = 0;
    while (clock.world_wait_turn(deadline)) {
      drain_telemetry();  // the cycle that just ran, against the truth at its time
      serve_ir_at(static_cast<std::int64_t>(world.time_ns()));  // its IR command takes effect now, at the cycle's time
      if (bridge) bridge->pump_to_bus();
      world.step_ticks(static_cast<std::uint64_t>(deadline - static_cast<std::int64_t>(world.time_ns())) /
                       SimWorld::kTickNs);
      if (bridge) bridge->pump_from_bus();
      if (options.on_cycle) options.on_cycle(world, world.time_s());
      frames.render_due(world, floor_frames, marker_frames);
      report_progress();
      poll_operator_stop();
      clock.world_give_turn();
    }
    loop_thread.join();
  } else {
    // Wall clock: the loop with its real-time set-up, the world paced to CLOCK_MONOTONIC.
    std::thread loop_thread([&] {
      const rt::RtSetupReport report = rt::apply_rt_setup(config.loop.rt);
      rt::print_rt_setup_report(config.loop.rt, report, stderr);
      rt::MonotonicClock clock;
      rt::PeriodicLoop<rt::MonotonicClock> executive(clock, period_ns);
      executive.run([&](std::uint64_t index, std::int64_t deadline) {
        const std::int64_t c0 = thread_cpu_ns();
        const std::int64_t t0 = clock.now_ns();
        const rt::CycleResult r = host.cycle(index, deadline);
        const std::int64_t dt = clock.now_ns() - t0;
        cpu_exec.add(thread_cpu_ns() - c0);
        wall_exec.add(dt);
        if (dt > period_ns) ++wall_over_period;
        return r;
      });
      stats = executive.stats();
      loop_done.store(true, std::memory_order_release);
    });
    rt::MonotonicClock wall;
    const std::int64_t t0 = wall.now_ns();
    while (!loop_done.load(std::memory_order_acquire)) {
      const std::int64_t target = wall.now_ns() - t0;
      while (static_cast<std::int64_t>(world.time_ns()) + static_cast<std::int64_t>(SimWorld::kTickNs) <= target) {
        if (bridge) bridge->pump_to_bus();
        {
          SpinLockGuard g(bus_lock);
          world.step_ticks(1);
        }
        if (bridge) bridge->pump_from_bus();
      }
      drain_telemetry();
      if (options.on_cycle) options.on_cycle(world, world.time_s());
      {
        SpinLockGuard g(bus_lock);
        frames.render_due(world, floor_frames, marker_frames);
      }
      report_progress();
      poll_operator_stop();
      wall.sleep_until(t0 + static_cast<std::int64_t>(world.time_ns()) + static_cast<std::int64_t>(SimWorld::kTickNs));
    }
    loop_thread.join();
  }
  drain_telemetry();
  // Let the last `stop` reach the humanoid.
  if (!options.realtime) serve_ir_at(static_cast<std::int64_t>(world.time_ns()));
  ir_link.stop();

  telemetry::MissionSummary& s = record.summary;
  s.mission_completed = host.outcome() == loop::MissionOutcome::kCompleted;
  s.abort_reason = host.outcome() == loop::MissionOutcome::kAborted ? loop::to_string(host.abort_reason()) : "";
  const coopnav::Pose2D H = world.T_world_humanoid();
  const coopnav::Pose2D end = host.path().end_pose();
  s.humanoid_final_position_error_m = std::hypot(H.x_m - end.x_m, H.y_m - end.y_m);
  s.humanoid_final_heading_error_deg = std::abs(rad_to_deg(wrap_angle(H.yaw_rad - end.yaw_rad)));
  s.ir_commands_sent = ir_link.status().commands_sent;
  s.duration_s = world.time_s();
  fill_map_figures(host, ws, record);
  fill_timing(stats, wall_exec, cpu_exec, period_ns, record);
  s.loop.wall_cycles_over_period = wall_over_period;
  return record;
}

}  // namespace coopnav::sim

#include "coopnav/runner/mission_runner.hpp"

#include <ctime>
#include <thread>

#include "coopnav/rt/lockstep_clock.hpp"
#include "coopnav/rt/periodic_loop.hpp"

namespace coopnav::runner {

namespace {

constexpr int kIrWaitTimeoutMs = 2000;  // a command is acknowledged in well under 1 ms on loopback

// CPU time of the calling thread (the loop thread's cost without preemption).
std::int64_t thread_cpu_ns() noexcept {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<std::int64_t>(ts.tv_sec) * 1'000'000'000 + ts.tv_nsec;
}

double us(std::int64_t ns) noexcept { return static_cast<double>(ns) * 1e-3; }

// The loop thread's measurements, written by it, read after join().
struct CycleTimes {
  rt::LatencyHistogram wall;
  rt::LatencyHistogram cpu;
  std::uint64_t wall_over_period = 0;
  rt::LoopStats stats;
};

// The loop on `clock`, each cycle timed on the wall clock and in CPU time.
template <typename Clock>
void run_loop(Clock& clock, loop::HostLoop& host, std::int64_t period_ns, const RunOptions& options, CycleTimes& times,
              SpscRing<CycleTiming, 1024>& timings) {
  rt::PeriodicLoop<Clock> executive(clock, period_ns);
  const rt::MonotonicClock wall;
  executive.run([&](std::uint64_t index, std::int64_t deadline) {
    if (options.on_loop_thread) options.on_loop_thread(index);
    const std::int64_t c0 = thread_cpu_ns();
    const std::int64_t t0 = wall.now_ns();
    const rt::CycleResult r = host.cycle(index, deadline);
    const std::int64_t dt = wall.now_ns() - t0;
    const std::int64_t cpu = thread_cpu_ns() - c0;
    times.cpu.add(cpu);
    times.wall.add(dt);
    if (options.on_timing) timings.push({index, deadline, dt, cpu});
    if (dt > period_ns) ++times.wall_over_period;
    return r;
  });
  if (options.on_loop_thread) options.on_loop_thread(kLoopThreadEnded);
  times.stats = executive.stats();
}

telemetry::LoopTiming timing_of(const CycleTimes& t, std::int64_t period_ns) {
  telemetry::LoopTiming l;
  l.period_ms = static_cast<double>(period_ns) * 1e-6;
  l.exec_p50_us = us(t.wall.percentile_ns(0.50));
  l.exec_p99_us = us(t.wall.percentile_ns(0.99));
  l.exec_p999_us = us(t.wall.percentile_ns(0.999));
  l.exec_max_us = us(t.wall.max_ns());
  l.exec_mean_us = t.wall.mean_ns() * 1e-3;
  l.exec_cpu_p50_us = us(t.cpu.percentile_ns(0.50));
  l.exec_cpu_p99_us = us(t.cpu.percentile_ns(0.99));
  l.exec_cpu_max_us = us(t.cpu.max_ns());
  l.wakeup_p99_us = us(t.stats.wakeup_latency.percentile_ns(0.99));
  l.wakeup_max_us = us(t.stats.wakeup_latency.max_ns());
  l.cycles = t.stats.cycles;
  l.overruns = t.stats.overruns;
  l.missed_cycles = t.stats.missed_cycles;
  l.wall_cycles_over_period = t.wall_over_period;
  return l;
}

}  // namespace

bool manoeuvring(const loop::CycleSnapshot& s) noexcept {
  using navigation::MissionPhase;
  return s.outcome == loop::MissionOutcome::kRunning &&
         (s.phase == MissionPhase::kCurveTurn || s.phase == MissionPhase::kCurveReposition ||
          s.follower != navigation::FollowerMode::kFollowing);
}

bool humanoid_waiting(const loop::CycleSnapshot& s) noexcept {
  return s.outcome == loop::MissionOutcome::kRunning && s.command == ir::HumanoidCommand::kStop &&
         (s.phase == navigation::MissionPhase::kCurveReposition || s.follower != navigation::FollowerMode::kFollowing);
}

MissionRunner::MissionRunner(const loop::HostConfig& config, Devices devices)
    : config_(config),
      devices_(devices),
      ir_channel_(devices.ir),
      host_(std::make_unique<loop::HostLoop>(
          config_, loop::LoopIo{devices.can, devices.floor_frames, devices.marker_frames, ir_channel_})),
      timings_(std::make_unique<SpscRing<CycleTiming, 1024>>()),
      map_scratch_(std::make_unique<loop::MapSnapshot>()) {}

void MissionRunner::drain(const RunOptions& options) {
  loop::CycleSnapshot s;
  while (host_->telemetry().pop(s)) {
    if (options.trajectory != nullptr) {
      if (options.truth) {
        const CycleTruth truth = options.truth();
        options.trajectory->add(s, &truth);
      } else {
        options.trajectory->add(s);
      }
    }
    if (options.on_snapshot) options.on_snapshot(s);
    path_.add(s.t_ns, s.robot, manoeuvring(s), humanoid_waiting(s));
    last_ = s;
  }
  CycleTiming t;
  while (timings_->pop(t)) {
    if (options.on_timing) options.on_timing(t);
  }
  while (host_->map_snapshots().pop(*map_scratch_)) {
    if (options.on_map) options.on_map(*map_scratch_);
  }
}

RunReport MissionRunner::run(Environment& environment, const RunOptions& options) {
  RunReport report;
  CycleTimes times;
  const std::int64_t period_ns = config_.loop.period_ns;
  const rt::MonotonicClock wall;
  auto poll_stop = [&] {
    // HostLoop::request_stop() is idempotent: passing the flag on every turn is harmless.
    if (options.stop_requested != nullptr && options.stop_requested->load(std::memory_order_relaxed))
      host_->request_stop();
  };
  auto flush_trajectory = [&] {
    if (options.trajectory != nullptr) options.trajectory->flush_due(wall.now_ns());
  };
  // Lock-step: the cycle's IR command takes effect at the cycle's time.
  auto serve_ir_at = [&](std::int64_t t_ns) {
    if (report.ir_stalled) return;
    devices_.ir.service_at(t_ns);
    if (!environment.serve_ir_until([&] { return devices_.ir.service_done(); }, kIrWaitTimeoutMs)) {
      report.ir_stalled = true;  // never on loopback; the run goes on without IR
    }
  };

  if (options.lock_step) {
    rt::LockStepClock clock;
    std::thread loop_thread([&] {
      run_loop(clock, *host_, period_ns, options, times, *timings_);
      clock.finish();
    });
    std::int64_t deadline = 0;
    while (clock.world_wait_turn(deadline)) {
      drain(options);  // the cycle that just ran, against the world at its time
      serve_ir_at(environment.now_ns());
      environment.advance_to(deadline);
      flush_trajectory();
      poll_stop();
      clock.world_give_turn();
    }
    loop_thread.join();
    drain(options);
    serve_ir_at(environment.now_ns());  // the last `stop` reaches the humanoid
    report.duration_s = static_cast<double>(environment.now_ns()) * 1e-9;
    // IrLink::stop() sends `stop` once more and waits for the answer: serve it.
    std::atomic<bool> stopped{false};
    std::thread stopper([&] {
      devices_.ir.stop();
      stopped.store(true, std::memory_order_release);
    });
    environment.serve_ir_until([&] { return stopped.load(std::memory_order_acquire); }, kIrWaitTimeoutMs);
    stopper.join();
  } else {
    std::atomic<bool> loop_done{false};
    const std::int64_t t0 = wall.now_ns();
    std::thread loop_thread([&] {
      report.rt = rt::apply_rt_setup(config_.loop.rt);
      rt::print_rt_setup_report(config_.loop.rt, report.rt, stderr);
      rt::MonotonicClock clock;
      run_loop(clock, *host_, period_ns, options, times, *timings_);
      loop_done.store(true, std::memory_order_release);
    });
    while (!loop_done.load(std::memory_order_acquire)) {
      environment.keep_pace(wall.now_ns() - t0);
      drain(options);
      flush_trajectory();
      poll_stop();
    }
    loop_thread.join();
    drain(options);
    report.rt_applied = true;
    report.duration_s = static_cast<double>(wall.now_ns() - t0) * 1e-9;
  }
  devices_.ir.stop();  // sends `stop` to the humanoid (lock-step: stopped above; a second call does nothing)
  report.outcome = host_->outcome();
  report.abort = host_->abort_reason();
  report.timing = timing_of(times, period_ns);
  report.ir = devices_.ir.status();
  report.can = devices_.can.counters();
  report.path = path_.figures();
  return report;
}

}  // namespace coopnav::runner

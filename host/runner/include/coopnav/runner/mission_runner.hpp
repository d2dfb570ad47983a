// coopnav/runner/mission_runner.hpp — the one assembly of the host loop:
// `coopnav run` (the robot) and `coopnav sim` (the world simulator) build a
// MissionRunner from the configuration and their device adapters and call
// run(); they differ only in what they pass (docs/architecture.md, "One
// runner").
//
//   Devices      the CAN port, the two frame exchanges the cameras fill, the
//                IRTrans client (started: its first `stop` acknowledged)
//   Environment  what happens beside the loop: on the robot, waiting for
//                signals while capture threads and boards run by themselves;
//                in the simulator, the world stepped to the loop's time
//                (lock-step) or to the wall clock (real time)
//   RunOptions   lock-step or real time, the operator's stop flag, the
//                trajectory file and (simulator) the truth for its rows
//
// Threads. The loop thread: rt::PeriodicLoop calling HostLoop::cycle(); in
// real time on CLOCK_MONOTONIC after the configuration's real-time set-up
// (loop.rt; refusals printed on stderr), in lock-step on an
// rt::LockStepClock. The calling thread (run()'s) is the other side: it drains
// the telemetry ring into the trajectory file and on_snapshot, polls the stop
// flag, and drives the Environment — between cycles in lock-step (the turn
// is handed over, so exactly one of the two runs at a time: deterministic,
// nothing depends on the wall clock), beside the loop in real time. Each
// cycle's wall and CPU execution time (CLOCK_THREAD_CPUTIME_ID) is measured
// on the loop thread in both modes.
//
// Lock-step order between two cycles: drain the snapshot of the cycle that
// ran (against the world at its time), have the IR link act at that time
// (IrLink::service_at) and the Environment serve its server until the link
// is done, then Environment::advance_to(next deadline), then the stop flag.
//
// At the end: the last snapshots drained, the last IR command served
// (lock-step), IrLink::stop() (sends `stop` to the humanoid), the trajectory
// file left to its owner (close() it).
//
// Memory: construction allocates the HostLoop (see host_loop.hpp); run()
// allocates only before the loop starts. The loop thread allocates nothing
// after its warm-up (TheLoopThreadDoesNotAllocateAfterWarmUp in
// tests/host/sim/test_mission_runs.cpp counts it through on_loop_thread).
// Not real-time code itself; throws what HostLoop's constructor throws.
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>

#include "coopnav/ir/ir_link.hpp"
#include "coopnav/loop/host_config.hpp"
#include "coopnav/loop/host_loop.hpp"
#include "coopnav/loop/ir_channel.hpp"
#include "coopnav/rt/frame_exchange.hpp"
#include "coopnav/rt/rt_setup.hpp"
#include "coopnav/runner/trajectory_file.hpp"
#include "coopnav/shared/can_port.hpp"
#include "coopnav/shared/spsc_ring.hpp"
#include "coopnav/telemetry/mission_record.hpp"
#include "coopnav/telemetry/path_figures.hpp"

namespace coopnav::runner {

struct Devices {
  CanPort& can;
  rt::FrameExchange& floor_frames;   // CV_8UC1, the floor camera's size
  rt::FrameExchange& marker_frames;  // CV_8UC3, the marker camera's size
  ir::IrLink& ir;                    // started; stepped exactly when the run is lock-step
};

// What runs beside the loop; every call on run()'s thread.
class Environment {
 public:
  virtual ~Environment() = default;
  // Lock-step: the world's time (the time of the cycle that just ran).
  virtual std::int64_t now_ns() const { return 0; }
  // Lock-step: serve the IRTrans server until done() (at most timeout_ms of
  // wall time, a guard); false when it timed out.
  virtual bool serve_ir_until(const std::function<bool()>& done, int timeout_ms) {
    (void)timeout_ms;
    return done();
  }
  // Lock-step: advance the world to deadline_ns, the next cycle's time.
  virtual void advance_to(std::int64_t deadline_ns) { (void)deadline_ns; }
  // Real time: called over and over while the loop runs; returns within
  // about 50 ms (it waits, keeps the world up with the wall clock, takes
  // signals). elapsed_ns: wall time since the loop started.
  virtual void keep_pace(std::int64_t elapsed_ns) { (void)elapsed_ns; }
};

// One cycle's execution time, measured on the loop thread (the live view's
// /loop/timing); pushed into a ring after the cycle, drained with the
// telemetry.
struct CycleTiming {
  std::uint64_t cycle = 0;
  std::int64_t t_ns = 0;     // the cycle's deadline
  std::int64_t wall_ns = 0;  // execution, wall clock
  std::int64_t cpu_ns = 0;   // execution, the loop thread's CPU time
};

struct RunOptions {
  bool lock_step = false;
  // Set from another thread or a signal handler: the next cycle ends the
  // mission as stopped by the operator (HostLoop::request_stop()).
  const std::atomic<bool>* stop_requested = nullptr;
  // Every drained snapshot goes here (may be null).
  TrajectoryFile* trajectory = nullptr;
  // With a trajectory opened with truth: the truth at the drained cycle.
  std::function<CycleTruth()> truth;
  // Every drained snapshot, in order, after the trajectory row.
  std::function<void(const loop::CycleSnapshot&)> on_snapshot;
  // Every cycle's timing (may be null; a full ring drops), and the map every
  // loop::kMapSnapshotEveryCycles cycles (may be null), on run()'s thread.
  std::function<void(const CycleTiming&)> on_timing;
  std::function<void(const loop::MapSnapshot&)> on_map;
  // On the LOOP thread before each cycle with its index, and once with
  // kLoopThreadEnded when the loop has ended. Must not allocate.
  std::function<void(std::uint64_t)> on_loop_thread;
};

inline constexpr std::uint64_t kLoopThreadEnded = ~std::uint64_t{0};

struct RunReport {
  loop::MissionOutcome outcome = loop::MissionOutcome::kRunning;
  loop::AbortReason abort = loop::AbortReason::kNone;
  double duration_s = 0.0;  // lock-step: simulated time; real time: wall time
  telemetry::LoopTiming timing;
  bool rt_applied = false;  // real time: the set-up below was tried
  rt::RtSetupReport rt;
  ir::IrLinkStatus ir;          // after stop()
  CanCounters can;              // the CAN port's, after the loop ended
  bool ir_stalled = false;      // lock-step: the IR server did not answer in time (the run went on without IR)
  telemetry::PathFigures path;  // of the EKF estimate, from every drained snapshot (the simulator adds the truth's)
};

// What a snapshot says about the manoeuvre (path_figures.hpp): a curve step
// or a P_D repositioning under way; the humanoid standing for it.
bool manoeuvring(const loop::CycleSnapshot& s) noexcept;
bool humanoid_waiting(const loop::CycleSnapshot& s) noexcept;

class MissionRunner {
 public:
  MissionRunner(const loop::HostConfig& config, Devices devices);
  MissionRunner(const MissionRunner&) = delete;
  MissionRunner& operator=(const MissionRunner&) = delete;

  loop::HostLoop& host() noexcept { return *host_; }
  const loop::HostLoop& host() const noexcept { return *host_; }
  // The last snapshot drained (run()'s thread; all zero before the first).
  const loop::CycleSnapshot& last_snapshot() const noexcept { return last_; }

  RunReport run(Environment& environment, const RunOptions& options);

 private:
  void drain(const RunOptions& options);

  loop::HostConfig config_;
  Devices devices_;
  loop::IrLinkChannel ir_channel_;
  std::unique_ptr<loop::HostLoop> host_;
  loop::CycleSnapshot last_{};
  std::unique_ptr<SpscRing<CycleTiming, 1024>> timings_;
  std::unique_ptr<loop::MapSnapshot> map_scratch_;
  telemetry::PathFigureMeter path_;
};

}  // namespace coopnav::runner

// coopnav/sim/mission_run.hpp — the main job in simulation: the host loop
// (host/loop) against the world simulator (world.hpp), everything real but
// the physics — the firmware cores on their plants, the CAN protocol, both
// cameras' images through the host's vision, the IRTrans client and server
// over TCP — then the run's summary figures from the ground truth.
//
// The loop is assembled and run by runner::MissionRunner, the same as on the
// robot (`coopnav run`); this driver passes it the world's adapters: the
// in-process CAN bus or SocketCAN, two frame exchanges the world renders
// into, the IRTrans client against the world's server, and a
// runner::Environment that advances the world.
//
// Lock-step (the default): the world advances to each cycle's deadline (1 ms
// ticks) between cycles, serves every IR command the loop requested, renders
// the frames that are due and records the cycle's snapshot against the truth.
// Simulated time alone decides everything, so the same scenario and seed
// give bit-identical results, as fast as the machine allows. Execution time
// is measured on the wall clock (exec_* figures); lock-step overruns are
// counted against simulated time (a cycle takes none of it), and cycles
// whose wall time exceeded the period are counted apart
// (wall_cycles_over_period).
//
// realtime = true: the loop runs on CLOCK_MONOTONIC with the configuration's
// real-time set-up (SCHED_FIFO, mlockall ... as permitted; reported), and
// the world paces itself to the wall clock (catching up after a slow
// render). Not deterministic.
//
// can_interface non-empty ("vcan0"): the loop talks SocketCAN on it, and the
// world bridges that interface to its in-process bus, so every CAN frame
// crosses the kernel. Otherwise the loop uses the world's in-process bus
// (behind a lock in realtime mode, handed over with the turn in lock-step).
//
// NOT real-time code itself: it allocates (the record), starts threads, and
// throws std::runtime_error with a clear message when the start-up fails
// (IRTrans server unreachable, CAN interface missing, bad mission).
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <string>

#include "coopnav/loop/host_config.hpp"
#include "coopnav/runner/mission_runner.hpp"
#include "coopnav/runner/trajectory_file.hpp"
#include "coopnav/sim/world.hpp"
#include "coopnav/sim/world_spec.hpp"
#include "coopnav/telemetry/mission_record.hpp"

namespace coopnav::sim {

struct MissionProgress {
  double sim_time_s = 0.0;
  double path_progress_m = 0.0;
  double path_length_m = 0.0;
  const char* phase = "";
};

struct MissionRunOptions {
  std::string scenario_name;  // for the summary
  std::string config_name;    // the host configuration file, for the summary
  std::uint32_t seed = 1;
  bool realtime = false;
  std::string can_interface;  // "" = in-process bus
  // IR server address the host uses; 0 = the world's own server. A closed port
  // makes the start-up fail (the "IR server unreachable" behaviour).
  std::uint16_t ir_port_override = 0;
  // Called on the world thread before each cycle (fault injection: power a
  // board off, take the IR server away). Simulated time in seconds.
  std::function<void(SimWorld&, double)> on_cycle;
  // Called on the LOOP thread before each cycle with its index, and once
  // after the loop ended with ~0 (tests count allocations there). Must not
  // allocate itself.
  std::function<void(std::uint64_t)> on_loop_thread;
  // Called about once per simulated second.
  std::function<void(const MissionProgress&)> progress;
  // Camera frames reach the host this long after their exposure (stamped with
  // the exposure time), as a webcam's do; 0..the shorter frame period.
  std::int64_t frame_age_ns = 0;
  // Both cameras deliver no frame from frames_stop_s until frames_resume_s
  // (simulated seconds; a camera that stopped mid-run); negative: never.
  double frames_stop_s = -1.0, frames_resume_s = -1.0;
  // Record one sample every N cycles (1 = every cycle).
  int record_every_cycles = 1;
  // Set (e.g. by a signal handler) to stop the mission as the operator would:
  // polled on the world thread between cycles, it becomes HostLoop::
  // request_stop(); the run ends "stopped by the operator" and its record
  // holds everything up to then. nullptr: not polled.
  const std::atomic<bool>* stop_requested = nullptr;
  // Every cycle's row, with the truth columns (opened with truth); null: none.
  runner::TrajectoryFile* trajectory = nullptr;
  // Every drained snapshot with the truth at its cycle, on the world thread
  // (e.g. a recorder's push(); must return quickly).
  std::function<void(const loop::CycleSnapshot&, const runner::CycleTruth&)> on_snapshot;
  // The runner's cycle timings and map snapshots (runner::RunOptions), on the world thread.
  std::function<void(const runner::CycleTiming&)> on_timing;
  std::function<void(const loop::MapSnapshot&)> on_map;
  // Taps on the two cameras' frame exchanges (the live view's images), called
  // on the world thread as frames are handed over; null: none.
  rt::FrameTap* floor_tap = nullptr;
  rt::FrameTap* marker_tap = nullptr;
};

using runner::kLoopThreadEnded;

// A run's record (samples for the plots, the truth figures), the runner's
// report and summary.json's text (runner/run_summary.hpp) for it.
struct MissionRun : telemetry::MissionRecord {
  runner::RunReport report;
  std::string summary_json;
};

// Runs the scenario's mission. `base`: the host configuration's tunable
// sections (mission_config.hpp says which come from the scenario).
MissionRun run_mission(const WorldScenario& scenario, const loop::HostConfig& base, const MissionRunOptions& options);

}  // namespace coopnav::sim

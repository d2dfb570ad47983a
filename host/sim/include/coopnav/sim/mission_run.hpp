// coopnav/sim/mission_run.hpp — the main job in simulation: the host loop
// (host/loop) against the world simulator (world.hpp), everything real but
// the physics — the firmware cores on their plants, the CAN protocol, both
// cameras' images through the host's vision, the IRTrans client and server
// over TCP — then the run's summary figures from the ground truth.
//
// Two threads in lock-step (the default): the loop thread runs
// rt::PeriodicLoop on a LockStepClock whose sleep_until(deadline) hands the
// turn to the world thread; that thread advances the world to the deadline
// (1 ms ticks), waits until the IRTrans server has every IR command the loop
// requested, renders the frames that are due into the loop's frame exchanges,
// records the previous cycle's snapshot against the truth, and hands the turn
// back. Simulated time alone decides everything, so the same scenario and seed
// give bit-identical results, as fast as the machine allows. The loop thread
// allocates nothing after start-up (TheLoopThreadDoesNotAllocateAfterWarmUp
// in tests/host/sim/test_mission_runs.cpp checks it after a warm-up).
// Execution time is measured on the wall clock (exec_* figures); lock-step
// overruns are counted against simulated time (a cycle takes none of it), and
// cycles whose wall time exceeded the period are counted apart
// (wall_cycles_over_period).
//
// realtime = true: the loop runs on CLOCK_MONOTONIC with the configuration's
// real-time set-up (SCHED_FIFO, mlockall ... as permitted; reported), and
// the world thread paces itself to the wall clock (catching up after a slow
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
  // Record one sample every N cycles (1 = every cycle).
  int record_every_cycles = 1;
  // Set (e.g. by a signal handler) to stop the mission as the operator would:
  // polled on the world thread between cycles, it becomes HostLoop::
  // request_stop(); the run ends "stopped by the operator" and its record
  // holds everything up to then. nullptr: not polled.
  const std::atomic<bool>* stop_requested = nullptr;
};

inline constexpr std::uint64_t kLoopThreadEnded = ~std::uint64_t{0};

// Runs the scenario's mission. `base`: the host configuration's tunable
// sections (mission_config.hpp says which come from the scenario).
telemetry::MissionRecord run_mission(const WorldScenario& scenario, const loop::HostConfig& base,
                                     const MissionRunOptions& options);

}  // namespace coopnav::sim

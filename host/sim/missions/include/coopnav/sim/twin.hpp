// coopnav/sim/twin.hpp — the digital twin: the world simulator in real time
// behind real interfaces, so that the unchanged `coopnav run --config
// config/twin.yaml` drives it as it would drive the robot (docs/twin.md).
//
//   boards   the world's wheel and pan-tilt boards (the firmware cores on
//            their plants) bridged to a SocketCAN interface (CanBridge), or
//            none (TwinBoards::kNone: real coopnav-board processes are on the
//            bus, and the simulated robot does not move; its head follows the
//            real pan-tilt board's PAN_TILT_STATUS on can.interface unless
//            follow_head is false)
//   cameras  each camera rendered at its configured frame period and handed
//            to `floor_out` / `marker_out` (`coopnav twin`: a V4L2 output
//            device, YUYV as a UVC webcam gives it)
//   IRTrans  the world's server on the configured port (TwinIr::kSim), or
//            none: the humanoid then never moves
//
// With neither boards nor IR nothing in the world moves: each camera's frame
// is rendered once and written again at the camera's rate (a still scene at
// a fraction of the cost, for slow machines and emulators).
//
// One thread: the world advances in 1 ms ticks to the wall clock
// (CLOCK_MONOTONIC), pumps CAN both ways each tick, renders and writes the
// frames that are due, and records the truth every `truth_period_ns`. It
// ends when `stop_requested` is set, or when the host has gone: it talked
// (CAN frames from the host, or an IR client) and then went silent for
// `host_gone_after_ns` (no CAN frame from the host and no IR client).
//
// Truth: TwinResult (the humanoid's errors against the scenario's mission
// path, counters) and, when `truth_csv` is given, one row per truth period:
// kTwinTruthColumns. t_mono_s is CLOCK_MONOTONIC, the clock `coopnav run`
// stamps its trajectory.csv with, so the two files line up.
//
// Not real-time code; the simulated boards' ticks run on this thread, so a
// slow render delays them (the world catches up: the counters say by how
// much). Allocates at start-up; throws std::runtime_error naming what failed
// (CAN interface missing, the IRTrans port in use).
#pragma once

#include <array>
#include <atomic>
#include <cstdint>
#include <functional>
#include <string>
#include <string_view>

#include <opencv2/core.hpp>

#include "coopnav/loop/host_config.hpp"
#include "coopnav/sim/world_spec.hpp"

namespace coopnav::sim {

enum class TwinBoards : std::uint8_t { kSim, kNone };
enum class TwinIr : std::uint8_t { kSim, kNone };

struct TwinOptions {
  std::uint32_t seed = 1;
  TwinBoards boards = TwinBoards::kSim;
  TwinIr ir = TwinIr::kSim;
  bool follow_head = true;                         // TwinBoards::kNone: the head at the real board's reported angles
  std::function<void(const cv::Mat&)> floor_out;   // CV_8UC1 frames; may be empty
  std::function<void(const cv::Mat&)> marker_out;  // CV_8UC3 frames; may be empty
  const std::atomic<bool>* stop_requested = nullptr;
  std::int64_t host_gone_after_ns = 2'000'000'000;
  std::int64_t truth_period_ns = 20'000'000;
  std::string truth_csv;  // "" = no file
  // About once a second of wall time.
  std::function<void(double t_s, std::uint64_t can_from_host, std::uint64_t ir_commands)> progress;
};

inline constexpr std::array<std::string_view, 10> kTwinTruthColumns = {
    "t_s",  // since the twin started
    "t_mono_s",
    "robot_true_x_m",
    "robot_true_y_m",
    "robot_true_yaw_deg",
    "humanoid_true_x_m",
    "humanoid_true_y_m",
    "humanoid_true_yaw_deg",
    "humanoid_command",  // ir::HumanoidCommand in force
    "pan_deg",
};

struct TwinResult {
  std::string end_reason;  // "host gone", "stopped (SIGINT/SIGTERM)"
  double duration_s = 0.0;
  std::uint64_t frames_floor = 0, frames_marker = 0;
  std::uint64_t can_from_host = 0, can_to_host = 0;
  std::uint64_t ir_commands = 0;
  std::uint64_t late_ticks = 0;
  std::uint64_t head_updates = 0;  // TwinBoards::kNone: head angles taken from the real board  // ticks run more than
                                   // one period late (the world fell behind the wall clock)
  double humanoid_max_lateral_deviation_m = 0.0;  // from the mission path, over the whole run
  double humanoid_final_position_error_m = 0.0;   // to the path's end point
  double humanoid_final_heading_error_deg = 0.0;
  double humanoid_walked_m = 0.0;
  double robot_distance_m = 0.0;
  std::uint64_t truth_rows = 0;
};

// `config`: the host's configuration (config/twin.yaml): can.interface,
// ir.port, both cameras' frame periods. The caller checks it against the
// scenario first (scenario_mismatches).
TwinResult run_twin(const WorldScenario& scenario, const loop::HostConfig& config, const TwinOptions& options);

// truth.json of a twin run.
std::string twin_summary_json(const std::string& scenario, std::uint32_t seed, const TwinResult& result);

}  // namespace coopnav::sim

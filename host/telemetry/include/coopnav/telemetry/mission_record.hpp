// coopnav/telemetry/mission_record.hpp — what one run of the main job records:
// a sample per recorded cycle (true and estimated poses of both robots) and
// the run's summary figures (MissionSummary). The simulator driver fills
// them; the mission report (mission_report.hpp) writes summary.json,
// trajectory.csv and the PNG plots from them.
//
// Memory: MissionRecord holds std::vectors reserved at start-up by its owner
// (the driver, never the real-time loop). Plain data, no behaviour.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "coopnav/estimation/pose2d.hpp"
#include "coopnav/telemetry/path_figures.hpp"
#include "coopnav/telemetry/slam_map_figures.hpp"

namespace coopnav::telemetry {

struct MissionSample {
  double t_s = 0.0;
  coopnav::Pose2D robot_true;            // T_world_robot, ground truth
  coopnav::Pose2D robot_estimate;        // EKF-SLAM
  coopnav::Pose2D humanoid_true;         // T_world_humanoid, ground truth
  coopnav::Pose2D humanoid_estimate;     // from the marker (last valid; see humanoid_estimate_valid)
  bool humanoid_estimate_valid = false;  // a marker pose was available this cycle
  double pan_rad = 0.0;                  // pan-tilt head, as the board reports it
  int humanoid_command = 0;              // ir::HumanoidCommand as an integer (see ir_codes.hpp)
  int follower_mode = 0;                 // navigation::FollowerMode as an integer
  int mission_phase = 0;                 // navigation::MissionPhase as an integer
  int landmarks = 0;
};

struct LoopTiming {
  double period_ms = 0.0;
  // exec_*: wall-clock execution time per cycle (see exec_cpu_* below).
  double exec_p50_us = 0.0, exec_p99_us = 0.0, exec_p999_us = 0.0, exec_max_us = 0.0, exec_mean_us = 0.0;
  double wakeup_p99_us = 0.0, wakeup_max_us = 0.0;
  std::uint64_t cycles = 0;
  std::uint64_t overruns = 0;
  std::uint64_t missed_cycles = 0;
  std::uint64_t wall_cycles_over_period = 0;  // lock-step: cycles whose wall-clock execution exceeded the period
  // The loop thread's CPU time per cycle (CLOCK_THREAD_CPUTIME_ID): the figure
  // that holds on a shared machine, where the wall time includes preemption.
  double exec_cpu_p50_us = 0.0, exec_cpu_p99_us = 0.0, exec_cpu_max_us = 0.0;
};

struct LineComparison {
  double true_rho_m = 0.0, true_alpha_rad = 0.0;
  bool found = false;
  double estimate_rho_m = 0.0, estimate_alpha_rad = 0.0;  // world frame
};

// The humanoid's estimated pose against the truth, over the cycles of the
// running mission in which a marker pose arrived: the raw marker pose and the
// pose filter's estimate (what navigation used) in the same cycles.
struct HumanoidPoseErrors {
  std::uint64_t samples = 0;
  double raw_median_m = 0.0, raw_max_m = 0.0;  // position error
  double filtered_median_m = 0.0, filtered_max_m = 0.0;
  double raw_median_deg = 0.0, raw_max_deg = 0.0;  // heading error
  double filtered_median_deg = 0.0, filtered_max_deg = 0.0;
  // The position relative to the robot (estimate in the SLAM pose's frame
  // against the truth in the true robot's): the error without SLAM's.
  double raw_relative_median_m = 0.0, raw_relative_max_m = 0.0;
  double filtered_relative_median_m = 0.0, filtered_relative_max_m = 0.0;
};

struct MissionSummary {
  std::string scenario;  // name or path
  std::uint32_t seed = 0;
  bool mission_completed = false;
  std::string abort_reason;                       // empty when completed
  double humanoid_max_lateral_deviation_m = 0.0;  // from the ideal path
  double humanoid_final_position_error_m = 0.0;   // to the path's end point
  double humanoid_final_heading_error_deg = 0.0;  // to the path's final heading
  double humanoid_open_loop_drift_hint_m =
      0.0;  // (optional) the scenario's open-loop drift over its length, 0 if unknown
  HumanoidPoseErrors humanoid_pose_error{};
  double marker_lost_max_s = 0.0;  // longest gap without a marker pose, outside P_D repositioning
  double marker_lost_total_s = 0.0;
  std::uint64_t ir_commands_sent = 0;
  double max_rho_error_m = 0.0;  // SLAM map vs the true lines (found lines)
  double max_alpha_error_deg = 0.0;
  int landmarks = 0;
  SlamMapFigures map;       // the map's summary keys (max_*_error above are the same figures)
  double duration_s = 0.0;  // simulated time of the run
  PathFigures path;         // of the true robot
  // Smallest distance from the true robot's footprint (a disc of the
  // follower's robot_radius_m) to any obstacle box; +inf without obstacles.
  double robot_min_obstacle_clearance_m = 0.0;
  LoopTiming loop;
};

struct MissionRecord {
  std::vector<MissionSample> samples;
  std::vector<coopnav::Pose2D> ideal_path;  // corner points of the ideal path (legs' starts and the end)
  std::vector<LineComparison> lines;        // true floor lines and the matched SLAM landmarks
  MissionSummary summary;
};

}  // namespace coopnav::telemetry

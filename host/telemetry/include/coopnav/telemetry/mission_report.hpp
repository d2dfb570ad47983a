// coopnav/telemetry/mission_report.hpp — the main job's outputs from
// one MissionRecord, written into a folder:
//   summary.json        the MissionSummary: scenario, seed, mission_completed, abort_reason ("" when
//                       completed), humanoid_max_lateral_deviation_m, humanoid_final_position_error_m,
//                       humanoid_final_heading_error_deg, humanoid_open_loop_drift_hint_m,
//                       marker_lost_max_s, marker_lost_total_s, ir_commands_sent, max_rho_error_m,
//                       max_alpha_error_deg, landmarks, duration_s, samples (rows of trajectory.csv),
//                       loop {period_ms, exec_p50_us, exec_p99_us, exec_p999_us, exec_max_us,
//                       exec_mean_us, wakeup_p99_us, wakeup_max_us, cycles, overruns, missed_cycles,
//                       wall_cycles_over_period}.
//                       A non-finite number (NaN, ±inf) is written as JSON null, so the file is
//                       always valid JSON.
//   trajectory.csv      a header row, then one row per MissionSample (columns: kTrajectoryColumns).
//                       Yaw angles in degrees wrapped to (-180, 180]. The humanoid's estimate
//                       columns hold "nan" when humanoid_estimate_valid is 0 (CsvWriter writes
//                       non-finite numbers as nan/inf; pandas and numpy read them as NaN).
//   top_view.png        both robots' true and estimated paths, the ideal path, the floor lines faint
//                       (thesis Figs. 4.15, 4.22; wheeled robot red, humanoid blue as there), scaled
//                       to the data's extent with a margin: the ground truth's extent, widened by the
//                       estimates by at most 5 m (a diverged estimate is drawn clipped).
//   robot_xy_theta.png, humanoid_xy_theta.png
//                       three stacked panels x, y, θ over a shared time axis, true vs estimated
//                       (Figs. 4.16–4.21). θ is unwrapped for the plot (no ±180° jumps).
//   slam_map.png        the true floor lines vs the SLAM landmarks (world frame) of record.lines.
//
// NOT real-time code: allocates strings and canvases, does file I/O. O(samples + pixels).
// Measured (-O2, a loaded 2-core machine): the whole call 0.8 s for 10^4 samples (CSV 0.11 s, top view
// 0.09 s, each time plot 0.12 s, SLAM map 0.02 s, the rest PNG encoding and file I/O), 4.6 s for 10^5.
#pragma once

#include <array>
#include <string>
#include <string_view>
#include <vector>

#include <opencv2/core.hpp>

#include "coopnav/telemetry/mission_record.hpp"

namespace coopnav::telemetry {

// Colours of the plots (BGR): the wheeled robot red, the humanoid blue, as in Fig. 4.15.
namespace mission_colours {
inline const cv::Scalar kRobotTrue{0, 0, 200};
inline const cv::Scalar kRobotEstimate{0, 150, 255};
inline const cv::Scalar kHumanoidTrue{200, 40, 0};
inline const cv::Scalar kHumanoidEstimate{255, 190, 60};
inline const cv::Scalar kIdealPath{0, 150, 0};
inline const cv::Scalar kFloorLine{160, 190, 215};  // faint tan, apart from the grey grid
inline const cv::Scalar kTrueLine{150, 150, 150};
inline const cv::Scalar kLandmark{0, 0, 230};
}  // namespace mission_colours

inline constexpr std::array<std::string_view, 20> kTrajectoryColumns = {
    "t_s",
    "robot_true_x_m",
    "robot_true_y_m",
    "robot_true_yaw_deg",
    "robot_est_x_m",
    "robot_est_y_m",
    "robot_est_yaw_deg",
    "humanoid_true_x_m",
    "humanoid_true_y_m",
    "humanoid_true_yaw_deg",
    "humanoid_est_valid",
    "humanoid_est_x_m",
    "humanoid_est_y_m",
    "humanoid_est_yaw_deg",
    "pan_deg",
    "humanoid_command",
    "follower_mode",
    "mission_phase",
    "landmarks",
    "robot_est_error_m"};  // |robot estimate − robot true| (position), for a quick look

// Creates out_dir (and its parents) and writes the files above into it, replacing earlier ones.
// Throws std::runtime_error naming the path when the folder cannot be created or a file cannot be written.
void write_mission_report(const MissionRecord& record, const std::string& out_dir);

// The file names write_mission_report writes, in the order it writes them.
std::vector<std::string> mission_report_files();

// The documents themselves (used by write_mission_report; exposed for tests and other writers).
std::string mission_summary_json(const MissionSummary& summary, std::size_t samples);
std::string mission_trajectory_csv(const std::vector<MissionSample>& samples);

}  // namespace coopnav::telemetry

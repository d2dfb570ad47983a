// coopnav/telemetry/mission_report.hpp — the main job's plots from one
// MissionRecord, written into a folder:
// summary.json and trajectory.csv are the runner's (runner/run_summary.hpp,
// runner/trajectory_file.hpp), written as the run goes.
//
//   top_view.png        both robots' true and estimated paths, the ideal path, the floor lines faint
//                       (thesis Figs. 4.15, 4.22; wheeled robot red, humanoid blue as there), scaled
//                       to the data's extent with a margin: the ground truth's extent, widened by the
//                       estimates by at most 5 m (a diverged estimate is drawn clipped).
//   robot_xy_theta.png, humanoid_xy_theta.png
//                       four stacked panels x, y, θ unwrapped, θ wrapped to (−180°, 180°]
//                       over a shared time axis, true vs estimated
//                       (Figs. 4.16–4.21). θ is unwrapped for the plot (no ±180° jumps).
//   slam_map.png        the true floor lines vs the SLAM landmarks (world frame) of record.lines.
//
// NOT real-time code: allocates strings and canvases, does file I/O. O(samples + pixels).
#pragma once

#include <string>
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

// Creates out_dir (and its parents) when missing; throws std::runtime_error naming it when it cannot, or
// when the path is not a folder.
void create_output_folder(const std::string& out_dir);

// Creates out_dir (create_output_folder) and writes the plots above into it, replacing earlier ones.
// Throws std::runtime_error naming the path when the folder cannot be created or a file cannot be written.
void write_mission_plots(const MissionRecord& record, const std::string& out_dir);

// The file names write_mission_plots writes, in the order it writes them.
std::vector<std::string> mission_plot_files();

}  // namespace coopnav::telemetry

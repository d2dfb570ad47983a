// mission_plots.hpp (internal to coopnav_telemetry) — the PNG plots of the
// mission report (mission_report.hpp says what each shows). NOT real-time
// code: allocates canvases, file I/O; O(samples + pixels). Each throws
// std::runtime_error naming the path when the file cannot be written.
#pragma once

#include <string>
#include <vector>

#include "coopnav/telemetry/mission_record.hpp"

namespace coopnav::telemetry {

inline constexpr const char* kTopViewFile = "top_view.png";
inline constexpr const char* kRobotXyThetaFile = "robot_xy_theta.png";
inline constexpr const char* kHumanoidXyThetaFile = "humanoid_xy_theta.png";
inline constexpr const char* kSlamMapFile = "slam_map.png";

enum class TrackedRobot { kWheeled, kHumanoid };

// Both robots' true and estimated paths, the ideal path and the floor lines (Figs. 4.15, 4.22).
void write_top_view_png(const MissionRecord& record, const std::string& path);
// x, y, θ of one robot over time, true vs estimated, three stacked panels (Figs. 4.16–4.21).
void write_xy_theta_png(const std::vector<MissionSample>& samples, TrackedRobot robot, const std::string& path);
// The true floor lines vs the SLAM landmarks in the world frame.
void write_slam_map_png(const MissionRecord& record, const std::string& path);

}  // namespace coopnav::telemetry

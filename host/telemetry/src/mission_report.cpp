#include "coopnav/telemetry/mission_report.hpp"

#include <filesystem>
#include <stdexcept>
#include <system_error>

#include "mission_plots.hpp"

namespace coopnav::telemetry {

void create_output_folder(const std::string& out_dir) {
  std::error_code ec;
  std::filesystem::create_directories(out_dir, ec);
  if (ec) throw std::runtime_error("cannot create the output folder '" + out_dir + "': " + ec.message());
  if (!std::filesystem::is_directory(out_dir, ec))
    throw std::runtime_error("the output path '" + out_dir + "' exists and is not a folder");
}

std::vector<std::string> mission_plot_files() {
  return {kTopViewFile, kRobotXyThetaFile, kHumanoidXyThetaFile, kSlamMapFile};
}

void write_mission_plots(const MissionRecord& record, const std::string& out_dir) {
  create_output_folder(out_dir);
  const std::filesystem::path dir(out_dir);
  write_top_view_png(record, (dir / kTopViewFile).string());
  write_xy_theta_png(record.samples, TrackedRobot::kWheeled, (dir / kRobotXyThetaFile).string());
  write_xy_theta_png(record.samples, TrackedRobot::kHumanoid, (dir / kHumanoidXyThetaFile).string());
  write_slam_map_png(record, (dir / kSlamMapFile).string());
}

}  // namespace coopnav::telemetry

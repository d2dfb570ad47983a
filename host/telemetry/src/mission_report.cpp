#include "coopnav/telemetry/mission_report.hpp"

#include <cmath>
#include <filesystem>
#include <limits>
#include <stdexcept>
#include <system_error>

#include "coopnav/common/angles.hpp"
#include "coopnav/telemetry/csv_writer.hpp"
#include "coopnav/telemetry/json_writer.hpp"
#include "mission_plots.hpp"

namespace coopnav::telemetry {

namespace {

constexpr const char* kSummaryFile = "summary.json";
constexpr const char* kTrajectoryFile = "trajectory.csv";

long long as_json_integer(std::uint64_t v) {
  constexpr auto kMax = static_cast<std::uint64_t>(std::numeric_limits<long long>::max());
  return static_cast<long long>(v > kMax ? kMax : v);
}

double yaw_deg(double yaw_rad) { return rad_to_deg(wrap_angle(yaw_rad)); }

void create_folder(const std::string& out_dir) {
  std::error_code ec;
  std::filesystem::create_directories(out_dir, ec);
  if (ec) throw std::runtime_error("cannot create the output folder '" + out_dir + "': " + ec.message());
  if (!std::filesystem::is_directory(out_dir, ec))
    throw std::runtime_error("the output path '" + out_dir + "' exists and is not a folder");
}

}  // namespace

std::vector<std::string> mission_report_files() {
  return {kSummaryFile, kTrajectoryFile, kTopViewFile, kRobotXyThetaFile, kHumanoidXyThetaFile, kSlamMapFile};
}

std::string mission_summary_json(const MissionSummary& s, std::size_t samples) {
  JsonWriter j;
  j.begin_object();
  j.key("scenario").value(s.scenario);
  j.key("seed").value(static_cast<long long>(s.seed));
  j.key("mission_completed").value(s.mission_completed);
  j.key("abort_reason").value(s.abort_reason);
  j.key("humanoid_max_lateral_deviation_m").value(s.humanoid_max_lateral_deviation_m);
  j.key("humanoid_final_position_error_m").value(s.humanoid_final_position_error_m);
  j.key("humanoid_final_heading_error_deg").value(s.humanoid_final_heading_error_deg);
  j.key("humanoid_open_loop_drift_hint_m").value(s.humanoid_open_loop_drift_hint_m);
  j.key("marker_lost_max_s").value(s.marker_lost_max_s);
  j.key("marker_lost_total_s").value(s.marker_lost_total_s);
  j.key("ir_commands_sent").value(as_json_integer(s.ir_commands_sent));
  j.key("max_rho_error_m").value(s.max_rho_error_m);
  j.key("max_alpha_error_deg").value(s.max_alpha_error_deg);
  j.key("landmarks").value(s.landmarks);
  j.key("duration_s").value(s.duration_s);
  j.key("samples").value(as_json_integer(samples));
  j.key("loop").begin_object();
  j.key("period_ms").value(s.loop.period_ms);
  j.key("exec_p50_us").value(s.loop.exec_p50_us);
  j.key("exec_p99_us").value(s.loop.exec_p99_us);
  j.key("exec_p999_us").value(s.loop.exec_p999_us);
  j.key("exec_max_us").value(s.loop.exec_max_us);
  j.key("exec_mean_us").value(s.loop.exec_mean_us);
  j.key("exec_cpu_p50_us").value(s.loop.exec_cpu_p50_us);
  j.key("exec_cpu_p99_us").value(s.loop.exec_cpu_p99_us);
  j.key("exec_cpu_max_us").value(s.loop.exec_cpu_max_us);
  j.key("wakeup_p99_us").value(s.loop.wakeup_p99_us);
  j.key("wakeup_max_us").value(s.loop.wakeup_max_us);
  j.key("cycles").value(as_json_integer(s.loop.cycles));
  j.key("overruns").value(as_json_integer(s.loop.overruns));
  j.key("missed_cycles").value(as_json_integer(s.loop.missed_cycles));
  j.key("wall_cycles_over_period").value(as_json_integer(s.loop.wall_cycles_over_period));
  j.end_object();
  j.end_object();
  return j.str() + "\n";
}

std::string mission_trajectory_csv(const std::vector<MissionSample>& samples) {
  CsvWriter csv(std::vector<std::string>(kTrajectoryColumns.begin(), kTrajectoryColumns.end()));
  constexpr double kNan = std::numeric_limits<double>::quiet_NaN();
  std::vector<double> row(kTrajectoryColumns.size());
  for (const MissionSample& m : samples) {
    const bool valid = m.humanoid_estimate_valid;
    row = {m.t_s,
           m.robot_true.x_m,
           m.robot_true.y_m,
           yaw_deg(m.robot_true.yaw_rad),
           m.robot_estimate.x_m,
           m.robot_estimate.y_m,
           yaw_deg(m.robot_estimate.yaw_rad),
           m.humanoid_true.x_m,
           m.humanoid_true.y_m,
           yaw_deg(m.humanoid_true.yaw_rad),
           valid ? 1.0 : 0.0,
           valid ? m.humanoid_estimate.x_m : kNan,
           valid ? m.humanoid_estimate.y_m : kNan,
           valid ? yaw_deg(m.humanoid_estimate.yaw_rad) : kNan,
           rad_to_deg(m.pan_rad),
           static_cast<double>(m.humanoid_command),
           static_cast<double>(m.follower_mode),
           static_cast<double>(m.mission_phase),
           static_cast<double>(m.landmarks),
           std::hypot(m.robot_estimate.x_m - m.robot_true.x_m, m.robot_estimate.y_m - m.robot_true.y_m)};
    csv.row(row);
  }
  return csv.str();
}

void write_mission_report(const MissionRecord& record, const std::string& out_dir) {
  create_folder(out_dir);
  const std::filesystem::path dir(out_dir);
  write_text_file((dir / kSummaryFile).string(), mission_summary_json(record.summary, record.samples.size()));
  write_text_file((dir / kTrajectoryFile).string(), mission_trajectory_csv(record.samples));
  write_top_view_png(record, (dir / kTopViewFile).string());
  write_xy_theta_png(record.samples, TrackedRobot::kWheeled, (dir / kRobotXyThetaFile).string());
  write_xy_theta_png(record.samples, TrackedRobot::kHumanoid, (dir / kHumanoidXyThetaFile).string());
  write_slam_map_png(record, (dir / kSlamMapFile).string());
}

}  // namespace coopnav::telemetry

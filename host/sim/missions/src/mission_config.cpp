#include "coopnav/sim/mission_config.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>

#include "coopnav/common/angles.hpp"
#include "coopnav/loop/floor_observer.hpp"
#include "coopnav/sim/camera_rig.hpp"
#include "coopnav/sim/floor_camera.hpp"

namespace coopnav::sim {

loop::HostConfig mission_host_config(const WorldScenario& ws, const loop::HostConfig& base,
                                     std::uint16_t irtrans_port) {
  const Scenario& s = ws.scenario;
  const WorldSpec& w = ws.world;
  if (w.mission.empty()) throw std::invalid_argument(s.source + ": the scenario has no `mission` section");
  loop::HostConfig c = base;
  c.robot.wheel_radius_m = s.odometry.wheel_radius_m;
  c.robot.baseline_m = s.odometry.baseline_m;
  c.robot.ticks_per_rev = s.odometry.ticks_per_rev;
  c.robot.start = s.robot.start;

  c.camera_floor.intrinsics = floor_camera_intrinsics(s.camera_floor);
  c.camera_floor.T_robot_camera = floor_camera_mount(s.camera_floor.mount);
  c.camera_floor.has_homography = false;
  c.camera_floor.threshold = s.camera_floor.threshold;
  c.camera_floor.local_threshold = s.camera_floor.local_threshold;
  c.camera_floor.hough_votes = loop::default_hough_votes(s.camera_floor.width_px, s.camera_floor.height_px);
  c.camera_floor.sigma_image_px = s.filter.sigma_image_px;
  c.camera_floor.sigma_rho_m = s.filter.sigma_rho_m;
  c.camera_floor.sigma_alpha_rad = s.filter.sigma_alpha_rad;
  c.slam.calibration_sigma_radius = s.filter.calibration_sigma_radius;
  c.slam.calibration_sigma_baseline = s.filter.calibration_sigma_baseline;
  if (s.odometry.noise_gain > 0.0) c.slam.odometry_noise_gain = s.odometry.noise_gain;

  const CameraMarkerSpec& m = w.camera_marker;
  c.camera_marker.intrinsics = marker_camera_intrinsics(m);
  c.camera_marker.pan_tilt = m.pan_tilt;
  c.camera_marker.p_pan_tilt_camera_m = m.p_pan_tilt_camera_m;

  // The pose filter's motion model: the humanoid's gait, as an exact calibration would give it.
  c.navigation.humanoid_filter.gait.walk_speed_m_s = w.humanoid.params.walk_speed_m_s;
  c.navigation.humanoid_filter.gait.backward_speed_m_s = w.humanoid.params.backward_speed_m_s;
  c.navigation.humanoid_filter.gait.turn_rate_rad_s = w.humanoid.params.turn_rate_rad_s;
  c.navigation.humanoid_filter.gait.command_latency_s = w.humanoid.params.command_latency_s;
  c.navigation.humanoid_filter.gait.speed_time_constant_s = 0.0;  // the simulated gait starts and stops at once
  c.mission.humanoid_start = w.humanoid.start;
  c.mission.legs = w.mission;
  c.navigation.obstacles.clear();
  for (const BoxObstacle& b : w.obstacles) {
    // Axis-aligned bounding box of the rotated box (conservative for the follower's collision checks).
    const double hx = 0.5 * (std::abs(std::cos(b.yaw_rad)) * b.length_m + std::abs(std::sin(b.yaw_rad)) * b.width_m);
    const double hy = 0.5 * (std::abs(std::sin(b.yaw_rad)) * b.length_m + std::abs(std::cos(b.yaw_rad)) * b.width_m);
    c.navigation.obstacles.push_back({b.x_m - hx, b.y_m - hy, b.x_m + hx, b.y_m + hy});
  }
  c.ir.host = "127.0.0.1";
  c.ir.port = irtrans_port;
  return c;
}

namespace {

class Comparison {
 public:
  void number(const std::string& key, double file, double scenario) {
    const double tolerance = 1e-6 * std::max({1.0, std::abs(file), std::abs(scenario)});
    if (!(std::abs(file - scenario) <= tolerance)) add(key, file, scenario);
  }
  void angle_deg(const std::string& key, double file_rad, double scenario_rad) {
    number(key, rad_to_deg(file_rad), rad_to_deg(scenario_rad));
  }
  void pose(const std::string& key, const coopnav::Pose2D& file, const coopnav::Pose2D& scenario) {
    number(key + ".x_m", file.x_m, scenario.x_m);
    number(key + ".y_m", file.y_m, scenario.y_m);
    angle_deg(key + ".yaw_deg", file.yaw_rad, scenario.yaw_rad);
  }
  void intrinsics(const std::string& key, const CameraIntrinsics& f, const CameraIntrinsics& s) {
    number(key + ".width_px", f.width_px, s.width_px);
    number(key + ".height_px", f.height_px, s.height_px);
    number(key + ".fx", f.fx, s.fx);
    number(key + ".fy", f.fy, s.fy);
    number(key + ".cx", f.cx, s.cx);
    number(key + ".cy", f.cy, s.cy);
    number(key + ".k1", f.k1, s.k1);
    number(key + ".k2", f.k2, s.k2);
    number(key + ".p1", f.p1, s.p1);
    number(key + ".p2", f.p2, s.p2);
    number(key + ".k3", f.k3, s.k3);
  }
  void vector(const std::string& key, const Eigen::Vector3d& f, const Eigen::Vector3d& s) {
    static const char* const axis[3] = {"x", "y", "z"};
    for (int i = 0; i < 3; ++i) number(key + "[" + axis[i] + "]", f[i], s[i]);
  }
  void text(const std::string& line) { lines_.push_back(line); }
  std::vector<std::string> lines() && { return std::move(lines_); }

 private:
  void add(const std::string& key, double file, double scenario) {
    char buf[160];
    std::snprintf(buf, sizeof buf, ": the file says %.9g, the scenario %.9g", file, scenario);
    lines_.push_back(key + buf);
  }
  std::vector<std::string> lines_;
};

}  // namespace

std::vector<std::string> scenario_mismatches(const WorldScenario& scenario, const loop::HostConfig& config) {
  const loop::HostConfig want = mission_host_config(scenario, config, config.ir.port);
  Comparison c;
  c.number("robot.wheel_radius_m", config.robot.wheel_radius_m, want.robot.wheel_radius_m);
  c.number("robot.baseline_m", config.robot.baseline_m, want.robot.baseline_m);
  c.number("robot.ticks_per_rev", config.robot.ticks_per_rev, want.robot.ticks_per_rev);
  c.pose("robot.start", config.robot.start, want.robot.start);
  c.intrinsics("camera_floor", config.camera_floor.intrinsics, want.camera_floor.intrinsics);
  const Eigen::Matrix4d mf = config.camera_floor.T_robot_camera.matrix();
  const Eigen::Matrix4d ms = want.camera_floor.T_robot_camera.matrix();
  for (int r = 0; r < 3; ++r)
    for (int k = 0; k < 4; ++k)
      c.number("camera_floor.mount (T_robot_camera[" + std::to_string(r) + "][" + std::to_string(k) + "])", mf(r, k),
               ms(r, k));
  c.intrinsics("camera_marker", config.camera_marker.intrinsics, want.camera_marker.intrinsics);
  c.vector("camera_marker.pan_tilt.pivot", config.camera_marker.pan_tilt.pivot_robot_m,
           want.camera_marker.pan_tilt.pivot_robot_m);
  c.vector("camera_marker.pan_tilt.camera", config.camera_marker.p_pan_tilt_camera_m,
           want.camera_marker.p_pan_tilt_camera_m);
  c.pose("mission.humanoid_start", config.mission.humanoid_start, want.mission.humanoid_start);
  if (config.mission.legs.size() != want.mission.legs.size()) {
    c.text("mission.legs: the file has " + std::to_string(config.mission.legs.size()) + ", the scenario " +
           std::to_string(want.mission.legs.size()));
  } else {
    for (std::size_t i = 0; i < want.mission.legs.size(); ++i) {
      const navigation::MissionLeg& f = config.mission.legs[i];
      const navigation::MissionLeg& s = want.mission.legs[i];
      const std::string key = "mission.legs[" + std::to_string(i) + "]";
      if (f.kind != s.kind) {
        c.text(key + ": a " + (f.kind == navigation::MissionLeg::Kind::kTurn ? "turn" : "straight") +
               " in the file, a " + (s.kind == navigation::MissionLeg::Kind::kTurn ? "turn" : "straight") +
               " in the scenario");
      } else if (s.kind == navigation::MissionLeg::Kind::kTurn) {
        c.angle_deg(key + ".turn_deg", f.value, s.value);
      } else {
        c.number(key + ".straight_m", f.value, s.value);
      }
    }
  }
  if (config.navigation.obstacles.size() != want.navigation.obstacles.size()) {
    c.text("navigation.obstacles: the file has " + std::to_string(config.navigation.obstacles.size()) +
           ", the scenario " + std::to_string(want.navigation.obstacles.size()));
  }
  return std::move(c).lines();
}

}  // namespace coopnav::sim

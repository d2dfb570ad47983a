#include "coopnav/sim/mission_config.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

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
  c.camera_floor.hough_votes = loop::default_hough_votes(s.camera_floor.width_px, s.camera_floor.height_px);
  c.camera_floor.sigma_image_px = s.filter.sigma_image_px;
  c.camera_floor.sigma_rho_m = s.filter.sigma_rho_m;
  c.camera_floor.sigma_alpha_rad = s.filter.sigma_alpha_rad;
  c.slam.calibration_sigma_radius = s.filter.calibration_sigma_radius;
  c.slam.calibration_sigma_baseline = s.filter.calibration_sigma_baseline;
  if (s.odometry.noise_gain > 0.0) c.slam.odometry_noise_gain = s.odometry.noise_gain;

  const CameraMarkerSpec& m = w.camera_marker;
  c.camera_marker.intrinsics = marker_camera_intrinsics(m);
  c.camera_marker.pan_tilt.pivot_robot_m = Eigen::Vector3d(m.mount.x_m, m.mount.y_m, m.mount.z_m);
  c.camera_marker.p_pantilt_camera_m = Eigen::Vector3d(m.mount.forward_m, 0.0, m.mount.up_m);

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

}  // namespace coopnav::sim

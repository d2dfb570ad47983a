// The wheeled robot, its pan-tilt camera and the humanoid for the humanoid-pose tests.
#pragma once

#include <array>

#include "coopnav/common/angles.hpp"
#include "coopnav/pose/humanoid_pose.hpp"

namespace coopnav::test {

inline CameraIntrinsics vga_camera() {
  CameraIntrinsics k;
  k.width_px = 640;
  k.height_px = 480;
  k.fx = k.fy = 600.0;
  k.cx = 319.5;
  k.cy = 239.5;
  return k;
}

inline pose::HumanoidPoseSetup vga_setup() {
  pose::HumanoidPoseSetup s;
  s.camera = vga_camera();
  return s;
}

// The camera's pose in the world through the same chain the estimator composes.
inline Eigen::Isometry3d T_world_camera_of(const pose::HumanoidPoseSetup& s, const coopnav::Pose2D& robot,
                                           double pan_rad, double tilt_rad) {
  return coopnav::to_isometry(robot) * pose::T_robot_pan_tilt(s.pan_tilt, pan_rad, tilt_rad) * s.T_pan_tilt_camera;
}

// Exact (distorted) pixel positions of the vertices of the marker on a humanoid at `humanoid`.
inline bool vertices_of(const pose::HumanoidPoseSetup& s, const Eigen::Isometry3d& T_world_camera,
                        const coopnav::Pose2D& humanoid, std::array<Eigen::Vector2d, 4>& px) {
  const Eigen::Isometry3d T_camera_marker =
      T_world_camera.inverse() * coopnav::to_isometry(humanoid) * pose::T_humanoid_marker(s.marker_mount);
  const pose::ModelPoints model = pose::rhombus_model_points(s.marker);
  for (std::size_t i = 0; i < 4; ++i) {
    if (!project(s.camera, T_camera_marker * model[i], px[i])) return false;
  }
  return true;
}

// A humanoid `distance_m` ahead of the camera's pivot along the robot's heading
// turned by `pan_rad`, `lateral_m` to the side, heading `relative_yaw_rad` away
// from the robot's line of sight.
inline coopnav::Pose2D humanoid_ahead(const coopnav::Pose2D& robot, double pan_rad, double distance_m, double lateral_m,
                                      double relative_yaw_rad) {
  const double bearing = robot.yaw_rad + pan_rad;
  return {robot.x_m + distance_m * std::cos(bearing) - lateral_m * std::sin(bearing),
          robot.y_m + distance_m * std::sin(bearing) + lateral_m * std::cos(bearing),
          wrap_angle(bearing + relative_yaw_rad)};
}

}  // namespace coopnav::test

// Synthetic views for the P4P tests: the rhombus model and random marker poses
// in front of a camera, projected exactly (normalised coordinates).
#pragma once

#include <cmath>
#include <random>

#include <Eigen/Geometry>

#include "coopnav/common/angles.hpp"
#include "coopnav/pose/kamata_p4p.hpp"

namespace coopnav::test {

// Rhombus vertices in the marker frame, perimeter order left, top, right, bottom
// (marker x right, y up, z out of the marker's face).
inline pose::ModelPoints rhombus_model(double width_m, double height_m) {
  return {Eigen::Vector3d(-width_m / 2, 0, 0), Eigen::Vector3d(0, height_m / 2, 0), Eigen::Vector3d(width_m / 2, 0, 0),
          Eigen::Vector3d(0, -height_m / 2, 0)};
}

// Exact normalised image coordinates X/Z, Y/Z (also for Z < 0: no visibility test).
inline pose::ImagePoints project_exact(const pose::ModelPoints& p, const Eigen::Isometry3d& T_camera_marker) {
  pose::ImagePoints x;
  for (std::size_t i = 0; i < pose::kP4PPointCount; ++i) {
    const Eigen::Vector3d q = T_camera_marker * p[i];
    x[i] = q.head<2>() / q.z();
  }
  return x;
}

// Marker facing the camera (marker z towards the camera, y up) at `p_camera_m`,
// then turned by yaw about its y axis, pitch about its x axis and roll about its z axis.
inline Eigen::Isometry3d marker_pose(const Eigen::Vector3d& p_camera_m, double yaw_rad, double pitch_rad,
                                     double roll_rad) {
  Eigen::Matrix3d R_facing;
  R_facing << 1, 0, 0, 0, -1, 0, 0, 0, -1;
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = R_facing * Eigen::AngleAxisd(yaw_rad, Eigen::Vector3d::UnitY()).toRotationMatrix() *
               Eigen::AngleAxisd(pitch_rad, Eigen::Vector3d::UnitX()).toRotationMatrix() *
               Eigen::AngleAxisd(roll_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  T.translation() = p_camera_m;
  return T;
}

// A random pose in front of the camera: 0.3..5 m away, within a 90° field of
// view, face turned up to 70° about each tilt axis, any roll.
inline Eigen::Isometry3d random_marker_pose(std::mt19937& rng) {
  std::uniform_real_distribution<double> depth(0.3, 5.0), lateral(-0.45, 0.45), tilt(-70.0, 70.0), roll(-180.0, 180.0);
  const double z = depth(rng);
  return marker_pose({lateral(rng) * z, lateral(rng) * z, z}, deg_to_rad(tilt(rng)), deg_to_rad(tilt(rng)),
                     deg_to_rad(roll(rng)));
}

inline double rotation_error_rad(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b) {
  return Eigen::AngleAxisd(a.transpose() * b).angle();
}

}  // namespace coopnav::test

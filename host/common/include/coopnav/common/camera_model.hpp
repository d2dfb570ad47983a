// coopnav/common/camera_model.hpp — pinhole camera with OpenCV's distortion
// model (k1, k2, p1, p2, k3), the one the host calibrates (host/calibration)
// and the simulator renders with (host/sim).
//
// All calls: no allocation, constant time (undistort: fixed 20 iterations),
// real-time safe.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace coopnav {

struct CameraIntrinsics {
  double fx = 0, fy = 0, cx = 0, cy = 0;
  double skew = 0;  // gamma of Eq. 2.16; OpenCV's model has 0
  double k1 = 0, k2 = 0, p1 = 0, p2 = 0, k3 = 0;
  int width_px = 0, height_px = 0;
};

// Normalised (x/z, y/z) -> distorted normalised coordinates (OpenCV model).
Eigen::Vector2d distort_normalized(const CameraIntrinsics& k, const Eigen::Vector2d& xn) noexcept;
// Inverse of distort_normalized by fixed-point iteration (as cv::undistortPoints).
Eigen::Vector2d undistort_normalized(const CameraIntrinsics& k, const Eigen::Vector2d& xd) noexcept;

// Point in the camera frame (z forward, x right, y down) -> pixel (u, v).
// Returns false (and leaves `uv` untouched) when the point is not in front of the camera.
bool project(const CameraIntrinsics& k, const Eigen::Vector3d& p_camera, Eigen::Vector2d& uv) noexcept;

// Pixel -> unit-depth ray (x, y, 1) in the camera frame, distortion removed.
Eigen::Vector3d unproject(const CameraIntrinsics& k, const Eigen::Vector2d& uv) noexcept;

// Pose on the robot of a camera at (x, y, z) looking forward and pitched
// down by pitch_rad (the floor camera's mount): image x to the robot's right,
// image up = forward. O(1), noexcept.
Eigen::Isometry3d pitched_camera_mount(double x_m, double y_m, double z_m, double pitch_rad) noexcept;

}  // namespace coopnav

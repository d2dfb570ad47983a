// coopnav/calibration/reprojection.hpp — projection of a pattern point with
// the analytic Jacobians the Levenberg-Marquardt refinement needs.
//
// Model: p_camera = R x + t (x on the pattern plane, z = 0), pinhole with
// OpenCV's distortion (coopnav::project, host/common), skew = 0 and k3 fixed.
// Parameters, in this order:
//   intrinsics (kIntrinsicParams = 8): fx, fy, cx, cy, k1, k2, p1, p2
//   pose (kPoseParams = 6): a rotation increment w (R <- exp([w]x) R, left
//   perturbation) and a translation increment dt (t <- t + dt).
//
// All calls: constant time, no allocation, real-time safe (noexcept).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "coopnav/common/camera_model.hpp"

namespace coopnav::calibration {

inline constexpr int kIntrinsicParams = 8;
inline constexpr int kPoseParams = 6;

using IntrinsicJacobian = Eigen::Matrix<double, 2, kIntrinsicParams>;
using PoseJacobian = Eigen::Matrix<double, 2, kPoseParams>;

// Projects pattern point (x, y, 0) seen from T_camera_pattern. Returns false
// when the point is not in front of the camera (outputs untouched). The
// Jacobians of (u, v) are written when the pointers are not null.
bool project_pattern_point(const CameraIntrinsics& k, const Eigen::Isometry3d& T_camera_pattern,
                           const Eigen::Vector2d& pattern_xy_m, Eigen::Vector2d& uv_px, IntrinsicJacobian* J_intrinsics,
                           PoseJacobian* J_pose) noexcept;

// Applies an intrinsic increment in the parameter order above.
void apply_intrinsic_increment(CameraIntrinsics& k, const Eigen::Matrix<double, kIntrinsicParams, 1>& delta) noexcept;

// Applies a pose increment (left rotation increment, translation increment).
void apply_pose_increment(Eigen::Isometry3d& T_camera_pattern,
                          const Eigen::Matrix<double, kPoseParams, 1>& delta) noexcept;

}  // namespace coopnav::calibration

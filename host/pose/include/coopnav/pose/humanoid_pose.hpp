// coopnav/pose/humanoid_pose.hpp — the humanoid's pose on the floor from the
// four marker vertices in the marker camera's image (thesis §4.1, §4.8):
//
//   T_world_humanoid = T_world_robot · T_robot_pantilt(pan, tilt)
//                      · T_pantilt_camera · T_camera_marker · T_marker_humanoid
//
// T_world_robot from SLAM (a floor pose), pan/tilt from the pan-tilt board,
// T_pantilt_camera a calibrated extrinsic, T_camera_marker from Kamata's P4P
// (plus an optional Gauss–Newton refinement), T_marker_humanoid from the mount
// (rhombus_marker_model.hpp). The result is reduced to (x, y, θ): the origin's
// floor position and the heading of the humanoid's x axis.
//
// Covariance (first order): Σ = σ² J Jᵀ + J_r Σ_robot J_rᵀ, where J (3x8) is
// the derivative of (x, y, θ) with respect to the eight vertex pixel
// coordinates (central differences through the whole chain, 16 extra solves)
// and J_r (3x3) the analytic derivative with respect to the robot's pose.
//
// estimate_humanoid_pose(): O(1) (17 P4P solves and refinements), no allocation, no
// exceptions, real-time safe.
#pragma once

#include <array>
#include <cstdint>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "coopnav/common/camera_model.hpp"
#include "coopnav/common/pose2d.hpp"
#include "coopnav/pose/kamata_p4p.hpp"
#include "coopnav/pose/pose_refine.hpp"
#include "coopnav/pose/rhombus_marker_model.hpp"

namespace coopnav::pose {

using coopnav::Pose2D;  // common/pose2d.hpp, with to_isometry()
// (x, y) of the origin and heading of the x axis projected on the floor.
Pose2D floor_pose_of(const Eigen::Isometry3d& T_world_body) noexcept;

// Pan about the robot's z axis, then tilt about the panned y axis (positive
// tilt looks down), both axes through `pivot_robot_m`.
struct PanTiltMount {
  Eigen::Vector3d pivot_robot_m{0.0, 0.0, 0.30};
};
Eigen::Isometry3d T_robot_pantilt(const PanTiltMount& mount, double pan_rad, double tilt_rad) noexcept;

// A camera looking along the pan-tilt head's x axis (camera z = x, camera x =
// -y, camera y = -z), its centre at `p_pantilt_camera_m`: the nominal
// T_pantilt_camera before calibration.
Eigen::Isometry3d T_pantilt_camera_forward(const Eigen::Vector3d& p_pantilt_camera_m) noexcept;

struct HumanoidPoseSetup {
  CameraIntrinsics camera{};
  PanTiltMount pan_tilt{};
  Eigen::Isometry3d T_pantilt_camera = T_pantilt_camera_forward(Eigen::Vector3d(0.03, 0.0, 0.02));
  MarkerMount marker_mount{};
  RhombusGeometry marker{};
  double vertex_sigma_px = 0.5;                      // vertex position noise, for the covariance
  int refine_iterations = kDefaultRefineIterations;  // Gauss–Newton (LM) after Kamata (0: Kamata alone)
};

struct HumanoidPoseEstimate {
  Pose2D world_humanoid;                                 // (x, y, θ) in the world
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();  // of (x_m, y_m, yaw_rad)
  Eigen::Isometry3d T_camera_marker = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d T_world_humanoid = Eigen::Isometry3d::Identity();
};

enum class HumanoidPoseStatus : std::uint8_t {
  kOk = 0,
  kP4PFailed,         // see the P4PStatus written to *p4p_status
  kCovarianceFailed,  // a perturbed solve failed (the view is near a degeneracy)
};

// The pose alone (no covariance; out.covariance is left as it was): one P4P
// solve. On failure `out` is left untouched.
HumanoidPoseStatus solve_humanoid_pose(const HumanoidPoseSetup& setup,
                                       const std::array<Eigen::Vector2d, 4>& vertices_px, const Pose2D& world_robot,
                                       double pan_rad, double tilt_rad, HumanoidPoseEstimate& out,
                                       P4PStatus* p4p_status = nullptr) noexcept;

// The pose and its covariance. vertices_px: left, top, right, bottom
// (RhombusDetection order), distorted pixel coordinates. On failure `out` is
// left untouched.
HumanoidPoseStatus estimate_humanoid_pose(const HumanoidPoseSetup& setup,
                                          const std::array<Eigen::Vector2d, 4>& vertices_px, const Pose2D& world_robot,
                                          double pan_rad, double tilt_rad, const Eigen::Matrix3d& robot_covariance,
                                          HumanoidPoseEstimate& out, P4PStatus* p4p_status = nullptr) noexcept;

}  // namespace coopnav::pose

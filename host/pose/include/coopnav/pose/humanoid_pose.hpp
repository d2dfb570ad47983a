// coopnav/pose/humanoid_pose.hpp — the humanoid's pose on the floor from the
// four marker vertices in the marker camera's image (thesis §4.1, §4.8):
//
//   T_world_humanoid = T_world_robot · T_robot_pan_tilt(pan, tilt)
//                      · T_pan_tilt_camera · T_camera_marker · T_marker_humanoid
//
// T_world_robot from SLAM (a floor pose), pan/tilt from the pan-tilt board,
// T_pan_tilt_camera a calibrated extrinsic, T_camera_marker from the marker
// solver (setup.solver: the two-branch planar solver of planar_pose.hpp, seeded
// by Kamata's P4P, or — the earlier path — Kamata's P4P plus an optional
// Gauss–Newton refinement), T_marker_humanoid from the mount
// (rhombus_marker_model.hpp). The result is reduced to (x, y, θ): the origin's
// floor position and the heading of the humanoid's x axis.
//
// Covariance (first order): Σ = J_m Σ_m J_mᵀ + J_r Σ_robot J_rᵀ.
//  - Two-branch solver: Σ_m = σ²(JᵀJ)⁻¹, the 6x6 covariance of the marker pose
//    at the optimum (planar_pose.hpp; σ = vertex_sigma_px / √(fx·fy), lens
//    distortion's local scale ignored), and J_m (3x6) the analytic derivative
//    of (x, y, θ) with respect to that pose's perturbation. No extra solves.
//  - Kamata + refinement: J_m Σ_m J_mᵀ = σ² J Jᵀ with J (3x8) the derivative of
//    (x, y, θ) with respect to the eight vertex pixel coordinates (central
//    differences through the whole chain, 16 extra solves).
//  J_r (3x3) is the analytic derivative with respect to the robot's pose.
//
// solve_humanoid_pose(), estimate_humanoid_pose(): O(1) (one two-branch solve;
// or 17 P4P solves and refinements on the earlier path), memory: the estimate
// (992 bytes on x86-64) on the caller's stack, no allocation, no exceptions, real-time safe.
#pragma once

#include <array>
#include <cstdint>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "coopnav/common/camera_model.hpp"
#include "coopnav/common/pose2d.hpp"
#include "coopnav/pose/kamata_p4p.hpp"
#include "coopnav/pose/pan_tilt_mount.hpp"
#include "coopnav/pose/planar_pose.hpp"
#include "coopnav/pose/pose_refine.hpp"
#include "coopnav/pose/rhombus_marker_model.hpp"

namespace coopnav::pose {

using coopnav::Pose2D;  // common/pose2d.hpp, with to_isometry()
// (x, y) of the origin and heading of the x axis projected on the floor.
Pose2D floor_pose_of(const Eigen::Isometry3d& T_world_body) noexcept;

enum class MarkerSolver : std::uint8_t {
  kTwoBranch = 0,      // solve_planar_pose(): both planar minima, chosen (planar_pose.hpp)
  kKamataRefined = 1,  // solve_kamata_p4p() + refine_pose_gauss_newton(refine_iterations)
};

struct HumanoidPoseSetup {
  CameraIntrinsics camera{};
  PanTiltMount pan_tilt{};
  Eigen::Isometry3d T_pan_tilt_camera = T_pan_tilt_camera_forward(Eigen::Vector3d(0.03, 0.0, 0.02));
  MarkerMount marker_mount{};
  RhombusGeometry marker{};
  double vertex_sigma_px = 0.5;  // vertex position noise, for the covariance
  MarkerSolver solver = MarkerSolver::kTwoBranch;
  PlanarPoseConfig planar{};                         // its vertex_sigma is replaced by vertex_sigma_px / √(fx·fy)
  int refine_iterations = kDefaultRefineIterations;  // kKamataRefined: LM after Kamata (0: Kamata alone)
};

struct HumanoidPoseEstimate {
  Pose2D world_humanoid;                                 // (x, y, θ) in the world
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();  // of (x_m, y_m, yaw_rad)
  Eigen::Isometry3d T_camera_marker = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d T_world_humanoid = Eigen::Isometry3d::Identity();
  // The marker's other planar minimum reduced the same way (= world_humanoid
  // when there is none, or on the kKamataRefined path): a filter may fall back
  // on it when world_humanoid fails its gate.
  Pose2D world_humanoid_alternative;
  // The two-branch solver's result: branch, closeness, 6x6 covariance of
  // T_camera_marker (default-constructed on the kKamataRefined path).
  PlanarPoseResult marker{};
};

enum class HumanoidPoseStatus : std::uint8_t {
  kOk = 0,
  kP4PFailed,         // see the P4PStatus written to *p4p_status
  kCovarianceFailed,  // a perturbed solve failed (the view is near a degeneracy)
  kMarkerPoseFailed,  // the two-branch solver failed: see the PlanarPoseStatus in HumanoidPoseOptions
};

// Optional inputs and outputs of a solve.
struct HumanoidPoseOptions {
  // The humanoid's last floor pose: decides a close branch choice (the
  // candidate whose marker normal is nearer that pose's, seen from the current
  // camera, is taken). Two-branch solver only.
  const Pose2D* previous_world_humanoid = nullptr;
  PlanarPoseCounters* counters = nullptr;     // counts every two-branch outcome
  P4PStatus* p4p_status = nullptr;            // Kamata's status (both solvers)
  PlanarPoseStatus* planar_status = nullptr;  // the two-branch solver's status
};

// The pose alone (no covariance; out.covariance is left as it was; on the
// two-branch path out.marker.covariance is filled). On failure `out` is left untouched.
HumanoidPoseStatus solve_humanoid_pose(const HumanoidPoseSetup& setup,
                                       const std::array<Eigen::Vector2d, 4>& vertices_px, const Pose2D& world_robot,
                                       double pan_rad, double tilt_rad, HumanoidPoseEstimate& out,
                                       P4PStatus* p4p_status = nullptr) noexcept;
HumanoidPoseStatus solve_humanoid_pose(const HumanoidPoseSetup& setup,
                                       const std::array<Eigen::Vector2d, 4>& vertices_px, const Pose2D& world_robot,
                                       double pan_rad, double tilt_rad, const HumanoidPoseOptions& options,
                                       HumanoidPoseEstimate& out) noexcept;

// The pose and its covariance. vertices_px: left, top, right, bottom
// (RhombusDetection order), distorted pixel coordinates. On failure `out` is
// left untouched.
HumanoidPoseStatus estimate_humanoid_pose(const HumanoidPoseSetup& setup,
                                          const std::array<Eigen::Vector2d, 4>& vertices_px, const Pose2D& world_robot,
                                          double pan_rad, double tilt_rad, const Eigen::Matrix3d& robot_covariance,
                                          HumanoidPoseEstimate& out, P4PStatus* p4p_status = nullptr) noexcept;
HumanoidPoseStatus estimate_humanoid_pose(const HumanoidPoseSetup& setup,
                                          const std::array<Eigen::Vector2d, 4>& vertices_px, const Pose2D& world_robot,
                                          double pan_rad, double tilt_rad, const Eigen::Matrix3d& robot_covariance,
                                          const HumanoidPoseOptions& options, HumanoidPoseEstimate& out) noexcept;

// d(x, y, θ of T_world_camera · T_camera_marker · T_marker_humanoid) / d xi,
// xi = (ω, v) the perturbation R_cm <- exp(ω)·R_cm, t_cm <- t_cm + v of
// planar_pose.hpp. O(1).
Eigen::Matrix<double, 3, 6> floor_pose_jacobian(const Eigen::Isometry3d& T_world_camera,
                                                const Eigen::Isometry3d& T_camera_marker,
                                                const Eigen::Isometry3d& T_marker_humanoid) noexcept;

}  // namespace coopnav::pose

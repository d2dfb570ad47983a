// coopnav/estimation/line_model.hpp — floor-line landmarks and the sensor
// model of thesis §3.3.2.
//
// A line is ρ = x cos α + y sin α (Eq. 3.18); (ρ, α) and (−ρ, α + π) are the
// same line. Landmarks (ρF, αF) are in the filter's fixed frame F (Eq. 3.20);
// measurements (ρM, αM) in the robot frame M (Eq. 3.21).
//
// Frame convention: coopnav's robot frame (x forward, y left) IS the mobile
// frame M, so θ^F_M = θ_t and the thesis's ±π/2 of Eq. 3.19 (its M frame has
// x to the right) becomes 0 here. Eq. 3.25 and 3.26 then read
//   3.25:  ρM =  ρF − x cos αF − y sin αF,   αM = αF − θ
//   3.26:  ρM = −ρF + x cos αF + y sin αF,   αM = αF − θ + π
// (the two differ by the (−ρ, α + π) equivalence); the one whose αM is closer
// to the measured αM is used. H of Eq. 3.27 is given in full: the thesis's
// matrix omits ∂ρM/∂αF = x sin αF − y cos αF, which is included here.
//
// Every function: no allocation, constant time, noexcept, real-time safe.
#pragma once

#include <Eigen/Core>

#include "coopnav/estimation/pose2d.hpp"

namespace coopnav::estimation {

struct Line2D {
  double rho_m = 0.0;
  double alpha_rad = 0.0;
};

// Same line with ρ >= 0 and α wrapped to (−π, π].
Line2D canonical(const Line2D& line) noexcept;

enum class SensorBranch { kEq325, kEq326 };

// Expected measurement of landmark `lm` from `pose` by one branch.
Line2D expected_measurement(const Pose2D& pose, const Line2D& lm, SensorBranch branch) noexcept;

// The closest-α choice of §3.3.2: the branch whose αM is nearer (wrapped) to `measured`.
SensorBranch closest_branch(const Pose2D& pose, const Line2D& lm, const Line2D& measured) noexcept;

// Innovation z − h(s) with the angle wrapped to (−π, π] (Eq. 3.3).
Eigen::Vector2d innovation(const Line2D& measured, const Line2D& expected) noexcept;

// H (Eq. 3.27) split into its non-zero blocks: ∂h/∂(x, y, θ) and ∂h/∂(ρF, αF).
struct SensorJacobian {
  Eigen::Matrix<double, 2, 3> robot;
  Eigen::Matrix2d landmark;
};
SensorJacobian jacobian_H(const Pose2D& pose, const Line2D& lm, SensorBranch branch) noexcept;

// Inverse model (§3.3.3, used for association and initialisation): the line in
// F seen as `measured` from `pose`, canonical (ρF >= 0).
Line2D landmark_from_measurement(const Pose2D& pose, const Line2D& measured) noexcept;

// Jacobians of landmark_from_measurement w.r.t. the pose and the measurement
// (the new landmark's covariance is J_pose Σ_rr J_poseᵀ + J_meas Q J_measᵀ).
struct InverseJacobian {
  Eigen::Matrix<double, 2, 3> pose;
  Eigen::Matrix2d measurement;
};
InverseJacobian jacobian_inverse(const Pose2D& pose, const Line2D& measured) noexcept;

}  // namespace coopnav::estimation

// coopnav/estimation/odometry_model.hpp — the differential-drive motion model
// of thesis §3.3.1 with odometry as the input (Thrun's approach, Eq. 3.11–3.14).
//
//   ΔL = (Δθ_R r_R + Δθ_L r_L) / 2,   Δθ = (Δθ_R r_R − Δθ_L r_L) / b      Eq. 3.9
//   arc model (|Δθ| >= kStraightThresholdRad)                               Eq. 3.8
//   straight-line limit (|Δθ| <  kStraightThresholdRad)                     Eq. 3.10
//
// The switch: below kStraightThresholdRad = 1e-4 rad the arc formula loses
// accuracy to cancellation (its V Jacobian carries 1/Δθ² terms: relative error
// ~1e-16/Δθ² = 1e-8 at the threshold), while the straight model's truncation
// error is ΔL·|Δθ|/2 <= 5e-5·ΔL (0.5 µm per cm travelled) — both negligible.
// The straight model keeps θ_t = θ_{t-1} + Δθ (Eq. 3.10 writes θ_t = θ_{t-1},
// the Δθ → 0 limit; dropping a sub-threshold Δθ every step would accumulate).
//
// Jacobians: G (Eq. 3.15) and V (Eq. 3.16) for the arc case, derived here for
// r_R ≠ r_L (the thesis gives V only for r_R = r_L), and the straight-case
// Jacobians the thesis omits (footnote 3). M of Eq. 3.17.
//
// Every function: no allocation, constant time, noexcept, real-time safe.
#pragma once

#include <Eigen/Core>

#include "coopnav/estimation/pose2d.hpp"

namespace coopnav::estimation {

inline constexpr double kStraightThresholdRad = 1e-4;

struct DiffDriveGeometry {
  double wheel_radius_right_m = 0.0;  // r_R
  double wheel_radius_left_m = 0.0;   // r_L
  double baseline_m = 0.0;            // b
};

// Standard deviation of each wheel's angle error per radian turned (M_R, M_L of Eq. 3.17).
struct OdometryNoise {
  double gain_right = 0.0;
  double gain_left = 0.0;
};

enum class MotionCase { kArc, kStraight };

struct RobotDisplacement {
  double linear_m = 0.0;     // ΔL
  double angular_rad = 0.0;  // Δθ
};

// Eq. 3.9.
RobotDisplacement robot_displacement(const DiffDriveGeometry& g, const WheelIncrement& u) noexcept;

// Which of Eq. 3.8 / 3.10 applies to this increment.
MotionCase motion_case(const DiffDriveGeometry& g, const WheelIncrement& u) noexcept;

// p(s, u, 0) restricted to the robot pose (landmarks are static, Eq. 3.12).
// The returned yaw is wrapped to (−π, π].
Pose2D predict_pose(const Pose2D& pose, const DiffDriveGeometry& g, const WheelIncrement& u) noexcept;

// Odometry calibration (not in the thesis; estimated by EkfSlam alongside the
// pose): c = (c_R, c_L, c_b), the relative errors of the nominal geometry, so the
// filter's geometry is r_R (1 + c_R), r_L (1 + c_L), b (1 + c_b).
DiffDriveGeometry corrected_geometry(const DiffDriveGeometry& nominal, const Eigen::Vector3d& c) noexcept;

// ∂p/∂c at corrected_geometry(nominal, c). p depends on r_R, r_L only through
// d_R = r_R Δθ_R, d_L = r_L Δθ_L, so ∂p/∂c_R = V₀ Δθ_R / (1 + c_R) (V₀ the first
// column of V at the corrected geometry), likewise for c_L, and a change of b at
// fixed d_R, d_L only scales Δθ: ∂p/∂c_b = −b (Δθ / 2) (V₀ / r_R' − V₁ / r_L').
Eigen::Matrix3d jacobian_geometry(const Pose2D& pose, const DiffDriveGeometry& nominal, const Eigen::Vector3d& c,
                                  const WheelIncrement& u) noexcept;

// Robot block of G = ∂p/∂s (Eq. 3.15); the landmark block of G is the identity.
Eigen::Matrix3d jacobian_G(const Pose2D& pose, const DiffDriveGeometry& g, const WheelIncrement& u) noexcept;

// Robot rows of V = ∂p/∂ε, ε = [ε_R ε_L] (Eq. 3.16); landmark rows are zero.
Eigen::Matrix<double, 3, 2> jacobian_V(const Pose2D& pose, const DiffDriveGeometry& g,
                                       const WheelIncrement& u) noexcept;

// Eq. 3.17: diag((M_R|Δθ_R|)², (M_L|Δθ_L|)²).
Eigen::Matrix2d noise_M(const OdometryNoise& n, const WheelIncrement& u) noexcept;

}  // namespace coopnav::estimation

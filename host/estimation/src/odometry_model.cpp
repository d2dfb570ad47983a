#include "coopnav/estimation/odometry_model.hpp"

#include <cmath>

#include "coopnav/common/angles.hpp"

namespace coopnav::estimation {

RobotDisplacement robot_displacement(const DiffDriveGeometry& g, const WheelIncrement& u) noexcept {
  const double travel_right_m = u.right_rad * g.wheel_radius_right_m;
  const double travel_left_m = u.left_rad * g.wheel_radius_left_m;
  return {(travel_right_m + travel_left_m) / 2.0, (travel_right_m - travel_left_m) / g.baseline_m};  // Eq. 3.9
}

MotionCase motion_case(const DiffDriveGeometry& g, const WheelIncrement& u) noexcept {
  return std::abs(robot_displacement(g, u).angular_rad) < kStraightThresholdRad ? MotionCase::kStraight
                                                                                : MotionCase::kArc;
}

Pose2D predict_pose(const Pose2D& pose, const DiffDriveGeometry& g, const WheelIncrement& u) noexcept {
  const RobotDisplacement d = robot_displacement(g, u);
  const double th = pose.yaw_rad;
  if (std::abs(d.angular_rad) < kStraightThresholdRad) {
    // Eq. 3.10 (θ keeps Δθ, see the header).
    return {pose.x_m + d.linear_m * std::cos(th), pose.y_m + d.linear_m * std::sin(th), wrap_angle(th + d.angular_rad)};
  }
  // Eq. 3.8.
  const double radius_m = d.linear_m / d.angular_rad;
  const double beta = th + d.angular_rad;
  return {pose.x_m + radius_m * (std::sin(beta) - std::sin(th)), pose.y_m - radius_m * (std::cos(beta) - std::cos(th)),
          wrap_angle(beta)};
}

Eigen::Matrix3d jacobian_G(const Pose2D& pose, const DiffDriveGeometry& g, const WheelIncrement& u) noexcept {
  const RobotDisplacement d = robot_displacement(g, u);
  const double th = pose.yaw_rad;
  Eigen::Matrix3d G = Eigen::Matrix3d::Identity();
  if (std::abs(d.angular_rad) < kStraightThresholdRad) {
    // ∂(Eq. 3.10)/∂θ.
    G(0, 2) = -d.linear_m * std::sin(th);
    G(1, 2) = d.linear_m * std::cos(th);
  } else {
    // Eq. 3.15.
    const double radius_m = d.linear_m / d.angular_rad;
    const double beta = th + d.angular_rad;
    G(0, 2) = radius_m * (std::cos(beta) - std::cos(th));
    G(1, 2) = radius_m * (std::sin(beta) - std::sin(th));
  }
  return G;
}

Eigen::Matrix<double, 3, 2> jacobian_V(const Pose2D& pose, const DiffDriveGeometry& g,
                                       const WheelIncrement& u) noexcept {
  const RobotDisplacement d = robot_displacement(g, u);
  const double th = pose.yaw_rad;
  const double rR = g.wheel_radius_right_m, rL = g.wheel_radius_left_m, b = g.baseline_m;
  Eigen::Matrix<double, 3, 2> V;
  // Third row of Eq. 3.16: ∂Δθ/∂ε.
  V(2, 0) = rR / b;
  V(2, 1) = -rL / b;
  if (std::abs(d.angular_rad) < kStraightThresholdRad) {
    // ∂(Eq. 3.10)/∂ε (the thesis omits it, footnote 3).
    const double c = std::cos(th), s = std::sin(th);
    V(0, 0) = rR / 2.0 * c;
    V(0, 1) = rL / 2.0 * c;
    V(1, 0) = rR / 2.0 * s;
    V(1, 1) = rL / 2.0 * s;
    return V;
  }
  // Eq. 3.16 for r_R ≠ r_L. With R = ΔL/Δθ and β = θ + Δθ:
  //   ∂x/∂ε = ∂R/∂ε·(sin β − sin θ) + R·cos β·∂Δθ/∂ε
  //   ∂y/∂ε = −∂R/∂ε·(cos β − cos θ) + R·sin β·∂Δθ/∂ε
  // For r_R = r_L = r this is the thesis's V1·cos β + V2·(sin β − sin θ), etc.
  const double radius_m = d.linear_m / d.angular_rad;
  const double beta = th + d.angular_rad;
  const double dth2 = d.angular_rad * d.angular_rad;
  const double dR_dright = (rR / 2.0) / d.angular_rad - d.linear_m * (rR / b) / dth2;  // thesis V2 (·r/b)
  const double dR_dleft = (rL / 2.0) / d.angular_rad + d.linear_m * (rL / b) / dth2;   // thesis V3 (·r/b)
  const double sin_diff = std::sin(beta) - std::sin(th);
  const double cos_diff = std::cos(beta) - std::cos(th);
  V(0, 0) = dR_dright * sin_diff + radius_m * std::cos(beta) * V(2, 0);
  V(0, 1) = dR_dleft * sin_diff + radius_m * std::cos(beta) * V(2, 1);
  V(1, 0) = -dR_dright * cos_diff + radius_m * std::sin(beta) * V(2, 0);
  V(1, 1) = -dR_dleft * cos_diff + radius_m * std::sin(beta) * V(2, 1);
  return V;
}

Eigen::Matrix2d noise_M(const OdometryNoise& n, const WheelIncrement& u) noexcept {
  const double sr = n.gain_right * std::abs(u.right_rad);
  const double sl = n.gain_left * std::abs(u.left_rad);
  Eigen::Matrix2d M = Eigen::Matrix2d::Zero();
  M(0, 0) = sr * sr;  // Eq. 3.17
  M(1, 1) = sl * sl;
  return M;
}

DiffDriveGeometry corrected_geometry(const DiffDriveGeometry& nominal, const Eigen::Vector3d& c) noexcept {
  return {nominal.wheel_radius_right_m * (1.0 + c(0)), nominal.wheel_radius_left_m * (1.0 + c(1)),
          nominal.baseline_m * (1.0 + c(2))};
}

Eigen::Matrix3d jacobian_geometry(const Pose2D& pose, const DiffDriveGeometry& nominal, const Eigen::Vector3d& c,
                                  const WheelIncrement& u) noexcept {
  const DiffDriveGeometry g = corrected_geometry(nominal, c);
  const Eigen::Matrix<double, 3, 2> V = jacobian_V(pose, g, u);  // Eq. 3.16 at the corrected geometry
  const double d_theta = robot_displacement(g, u).angular_rad;
  Eigen::Matrix3d J;
  J.col(0) = V.col(0) * (u.right_rad / (1.0 + c(0)));
  J.col(1) = V.col(1) * (u.left_rad / (1.0 + c(1)));
  J.col(2) =
      -nominal.baseline_m * 0.5 * d_theta * (V.col(0) / g.wheel_radius_right_m - V.col(1) / g.wheel_radius_left_m);
  return J;
}

}  // namespace coopnav::estimation

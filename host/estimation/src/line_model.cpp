#include "coopnav/estimation/line_model.hpp"

#include <cmath>

#include "coopnav/common/angles.hpp"

namespace coopnav::estimation {

Line2D canonical(const Line2D& line) noexcept {
  if (line.rho_m < 0.0) return {-line.rho_m, wrap_angle(line.alpha_rad + kPi)};
  return {line.rho_m, wrap_angle(line.alpha_rad)};
}

Line2D expected_measurement(const Pose2D& pose, const Line2D& lm, SensorBranch branch) noexcept {
  const double along_m = pose.x_m * std::cos(lm.alpha_rad) + pose.y_m * std::sin(lm.alpha_rad);
  if (branch == SensorBranch::kEq325) {
    return {lm.rho_m - along_m, wrap_angle(lm.alpha_rad - pose.yaw_rad)};  // Eq. 3.25
  }
  return {-lm.rho_m + along_m, wrap_angle(lm.alpha_rad - pose.yaw_rad + kPi)};  // Eq. 3.26
}

SensorBranch closest_branch(const Pose2D& pose, const Line2D& lm, const Line2D& measured) noexcept {
  const double a325 = lm.alpha_rad - pose.yaw_rad;
  const double d325 = std::abs(wrap_angle(measured.alpha_rad - a325));
  const double d326 = std::abs(wrap_angle(measured.alpha_rad - (a325 + kPi)));
  return d325 <= d326 ? SensorBranch::kEq325 : SensorBranch::kEq326;
}

Eigen::Vector2d innovation(const Line2D& measured, const Line2D& expected) noexcept {
  return {measured.rho_m - expected.rho_m, wrap_angle(measured.alpha_rad - expected.alpha_rad)};
}

SensorJacobian jacobian_H(const Pose2D& pose, const Line2D& lm, SensorBranch branch) noexcept {
  const double c = std::cos(lm.alpha_rad), s = std::sin(lm.alpha_rad);
  const double sign = branch == SensorBranch::kEq325 ? 1.0 : -1.0;
  SensorJacobian J;
  // Eq. 3.27 (row ρ of Eq. 3.25 / 3.26, then row α).
  J.robot << -sign * c, -sign * s, 0.0,  //
      0.0, 0.0, -1.0;
  J.landmark << sign, sign * (pose.x_m * s - pose.y_m * c),  //
      0.0, 1.0;
  return J;
}

Line2D landmark_from_measurement(const Pose2D& pose, const Line2D& measured) noexcept {
  // Invert Eq. 3.25: αF = αM + θ, ρF = ρM + x cos αF + y sin αF.
  const double alpha_rad = wrap_angle(measured.alpha_rad + pose.yaw_rad);
  const double rho_m = measured.rho_m + pose.x_m * std::cos(alpha_rad) + pose.y_m * std::sin(alpha_rad);
  return canonical({rho_m, alpha_rad});
}

InverseJacobian jacobian_inverse(const Pose2D& pose, const Line2D& measured) noexcept {
  const double alpha_rad = measured.alpha_rad + pose.yaw_rad;
  const double c = std::cos(alpha_rad), s = std::sin(alpha_rad);
  const double rho_m = measured.rho_m + pose.x_m * c + pose.y_m * s;
  const double d_rho_d_alpha = -pose.x_m * s + pose.y_m * c;
  // canonical() negates ρ when it is negative; α only shifts by π.
  const double sign = rho_m < 0.0 ? -1.0 : 1.0;
  InverseJacobian J;
  J.pose << sign * c, sign * s, sign * d_rho_d_alpha,  //
      0.0, 0.0, 1.0;
  J.measurement << sign, sign * d_rho_d_alpha,  //
      0.0, 1.0;
  return J;
}

}  // namespace coopnav::estimation

#include "coopnav/common/pose2d.hpp"

#include <cmath>

#include "coopnav/common/angles.hpp"

namespace coopnav {

Pose2D compose(const Pose2D& a, const Pose2D& b) noexcept {
  const double c = std::cos(a.yaw_rad), s = std::sin(a.yaw_rad);
  return {a.x_m + c * b.x_m - s * b.y_m, a.y_m + s * b.x_m + c * b.y_m, wrap_angle(a.yaw_rad + b.yaw_rad)};
}

Pose2D inverse(const Pose2D& a) noexcept {
  const double c = std::cos(a.yaw_rad), s = std::sin(a.yaw_rad);
  return {-c * a.x_m - s * a.y_m, s * a.x_m - c * a.y_m, wrap_angle(-a.yaw_rad)};
}

Eigen::Isometry3d to_isometry(const Pose2D& p) noexcept {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = Eigen::AngleAxisd(p.yaw_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  T.translation() = Eigen::Vector3d(p.x_m, p.y_m, 0.0);
  return T;
}

}  // namespace coopnav

#include "coopnav/vision/floor_line_covariance.hpp"

#include <cmath>

#include "coopnav/vision/homography.hpp"

namespace coopnav::vision {

Eigen::Matrix2d floor_line_covariance(const Eigen::Matrix3d& H_floor_image, const Eigen::Vector2d& p0,
                                      const Eigen::Vector2d& p1, const RobotFloorLine& line,
                                      const FloorLineNoise& noise) noexcept {
  const Eigen::Vector2d dir_px = (p1 - p0).normalized();
  const Eigen::Vector2d normal_px(-dir_px.y(), dir_px.x());
  const Eigen::Vector2d n_floor(std::cos(line.alpha_rad), std::sin(line.alpha_rad));
  Eigen::Vector2d q[2];
  double sigma_m[2] = {0.0, 0.0};
  const Eigen::Vector2d ends[2] = {p0, p1};
  for (int i = 0; i < 2; ++i) {
    Eigen::Vector2d shifted;
    if (!apply_homography(H_floor_image, ends[i], q[i]) ||
        !apply_homography(H_floor_image, ends[i] + normal_px, shifted)) {
      return Eigen::Matrix2d::Zero();
    }
    sigma_m[i] = noise.sigma_image_px * std::abs(n_floor.dot(shifted - q[i]));
  }
  const Eigen::Vector2d d_floor(-n_floor.y(), n_floor.x());
  const double s0 = d_floor.dot(q[0]), s1 = d_floor.dot(q[1]);
  const double length_m = s1 - s0;
  if (std::abs(length_m) < 1e-6) return Eigen::Matrix2d::Zero();
  // [δρ, δα] = J [e0, e1]: ρ at s = 0 on the line through (s0, e0), (s1, e1).
  const double w1 = (0.0 - s0) / length_m, w0 = 1.0 - w1;
  Eigen::Matrix2d J;
  J << w0, w1, -1.0 / length_m, 1.0 / length_m;
  const Eigen::Matrix2d E = Eigen::Vector2d(sigma_m[0] * sigma_m[0], sigma_m[1] * sigma_m[1]).asDiagonal();
  const double sr = noise.sigma_rho_m, sa = noise.sigma_alpha_rad;
  return J * E * J.transpose() + Eigen::Matrix2d(Eigen::Vector2d(sr * sr, sa * sa).asDiagonal());
}

}  // namespace coopnav::vision

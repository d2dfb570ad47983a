#include "coopnav/calibration/homography.hpp"

#include <limits>

#include <Eigen/Dense>

namespace coopnav::calibration {
namespace {

Eigen::Vector2d project(const Eigen::Matrix3d& H, const Eigen::Vector2d& xy) noexcept {
  return (H * xy.homogeneous()).hnormalized();
}

// Gauss-Newton on sum |u_i - H(x_i)|^2 over the 8 entries of H with H(2,2) = 1.
void refine(std::span<const Eigen::Vector2d> xy, std::span<const Eigen::Vector2d> uv, Eigen::Matrix3d& H) noexcept {
  double prev_cost = std::numeric_limits<double>::infinity();
  for (int it = 0; it < kHomographyRefineIterations; ++it) {
    Eigen::Matrix<double, 8, 8> JtJ = Eigen::Matrix<double, 8, 8>::Zero();
    Eigen::Matrix<double, 8, 1> Jtr = Eigen::Matrix<double, 8, 1>::Zero();
    double cost = 0.0;
    for (std::size_t i = 0; i < xy.size(); ++i) {
      const Eigen::Vector3d X = xy[i].homogeneous();
      const Eigen::Vector3d q = H * X;
      const double w = q.z();
      const Eigen::Vector2d r(q.x() / w - uv[i].x(), q.y() / w - uv[i].y());
      cost += r.squaredNorm();
      Eigen::Matrix<double, 2, 8> J = Eigen::Matrix<double, 2, 8>::Zero();
      // Parameters: h11 h12 h13 h21 h22 h23 h31 h32.
      J.block<1, 3>(0, 0) = X.transpose() / w;
      J.block<1, 3>(1, 3) = X.transpose() / w;
      J(0, 6) = -q.x() * X.x() / (w * w);
      J(0, 7) = -q.x() * X.y() / (w * w);
      J(1, 6) = -q.y() * X.x() / (w * w);
      J(1, 7) = -q.y() * X.y() / (w * w);
      JtJ += J.transpose() * J;
      Jtr += J.transpose() * r;
    }
    if (!(cost < prev_cost) && it > 0) break;
    prev_cost = cost;
    const Eigen::Matrix<double, 8, 1> delta = JtJ.ldlt().solve(-Jtr);
    if (!delta.allFinite()) break;
    Eigen::Matrix3d H_new = H;
    for (int k = 0; k < 8; ++k) H_new(k / 3, k % 3) += delta(k);
    // Accept only an improving step (Gauss-Newton without damping may overshoot).
    double new_cost = 0.0;
    for (std::size_t i = 0; i < xy.size(); ++i) new_cost += (project(H_new, xy[i]) - uv[i]).squaredNorm();
    if (!(new_cost <= cost)) break;
    H = H_new;
    if (cost - new_cost <= 1e-15 * (1.0 + cost)) break;
  }
}

}  // namespace

HomographyStatus estimate_view_homography(std::span<const Eigen::Vector2d> pattern_xy_m,
                                          std::span<const Eigen::Vector2d> image_px,
                                          Eigen::Matrix3d& H_image_pattern) noexcept {
  Eigen::Matrix3d H;
  const HomographyStatus s = vision::estimate_homography(pattern_xy_m, image_px, H);
  if (s != HomographyStatus::kOk) return s;
  refine(pattern_xy_m, image_px, H);
  H_image_pattern = H;
  return HomographyStatus::kOk;
}

}  // namespace coopnav::calibration

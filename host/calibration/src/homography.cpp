#include "coopnav/calibration/homography.hpp"

#include <cmath>
#include <limits>

#include <Eigen/Dense>

namespace coopnav::calibration {
namespace {

// Hartley conditioning: translate the centroid to 0, scale the mean distance to sqrt(2).
Eigen::Matrix3d conditioning(const std::vector<Eigen::Vector2d>& pts) {
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();
  for (const auto& p : pts) mean += p;
  mean /= static_cast<double>(pts.size());
  double mean_dist = 0.0;
  for (const auto& p : pts) mean_dist += (p - mean).norm();
  mean_dist /= static_cast<double>(pts.size());
  const double s = mean_dist > 0.0 ? std::sqrt(2.0) / mean_dist : 1.0;
  Eigen::Matrix3d T;
  T << s, 0, -s * mean.x(), 0, s, -s * mean.y(), 0, 0, 1;
  return T;
}

Eigen::Vector2d transform(const Eigen::Matrix3d& T, const Eigen::Vector2d& p) {
  const Eigen::Vector3d q = T * p.homogeneous();
  return q.hnormalized();
}

// Gauss-Newton on sum |u_i - H(x_i)|^2 over the 8 entries of H with H(2,2) = 1.
void refine(const std::vector<Eigen::Vector2d>& xy, const std::vector<Eigen::Vector2d>& uv,
            Eigen::Matrix3d& H) {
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
    for (std::size_t i = 0; i < xy.size(); ++i) {
      new_cost += (apply_homography(H_new, xy[i]) - uv[i]).squaredNorm();
    }
    if (!(new_cost <= cost)) break;
    H = H_new;
    if (cost - new_cost <= 1e-15 * (1.0 + cost)) break;
  }
}

}  // namespace

Eigen::Vector2d apply_homography(const Eigen::Matrix3d& H, const Eigen::Vector2d& xy) noexcept {
  const Eigen::Vector3d q = H * xy.homogeneous();
  return q.hnormalized();
}

HomographyStatus estimate_homography(const std::vector<Eigen::Vector2d>& pattern_xy_m,
                                     const std::vector<Eigen::Vector2d>& image_px,
                                     Eigen::Matrix3d& H_image_pattern) {
  const std::size_t n = pattern_xy_m.size();
  if (n < static_cast<std::size_t>(kMinHomographyPoints) || image_px.size() != n) {
    return HomographyStatus::kTooFewPoints;
  }
  const Eigen::Matrix3d Tx = conditioning(pattern_xy_m);
  const Eigen::Matrix3d Tu = conditioning(image_px);

  // DLT: each correspondence gives two rows of L h = 0 (h = H row-major).
  Eigen::MatrixXd L(2 * n, 9);
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector2d x = transform(Tx, pattern_xy_m[i]);
    const Eigen::Vector2d u = transform(Tu, image_px[i]);
    const Eigen::Index r = static_cast<Eigen::Index>(2 * i);
    L.row(r) << x.x(), x.y(), 1, 0, 0, 0, -u.x() * x.x(), -u.x() * x.y(), -u.x();
    L.row(r + 1) << 0, 0, 0, x.x(), x.y(), 1, -u.y() * x.x(), -u.y() * x.y(), -u.y();
  }
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(L, Eigen::ComputeFullV);
  const Eigen::VectorXd& sv = svd.singularValues();
  // A unique solution needs a one-dimensional null space: the second smallest
  // singular value must stand clear of the smallest (collinear points fail here).
  if (!(sv(7) > 1e-9 * sv(0))) return HomographyStatus::kDegenerate;
  const Eigen::VectorXd h = svd.matrixV().col(8);
  Eigen::Matrix3d Hn;
  Hn << h(0), h(1), h(2), h(3), h(4), h(5), h(6), h(7), h(8);
  Eigen::Matrix3d H = Tu.inverse() * Hn * Tx;
  if (!(std::abs(H(2, 2)) > 1e-12 * H.norm())) return HomographyStatus::kDegenerate;
  H /= H(2, 2);
  refine(pattern_xy_m, image_px, H);
  H_image_pattern = H;
  return HomographyStatus::kOk;
}

}  // namespace coopnav::calibration

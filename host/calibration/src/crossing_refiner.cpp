#include "coopnav/calibration/crossing_refiner.hpp"

#include <cmath>

#include <Eigen/Dense>

namespace coopnav::calibration {
namespace {

struct WeightedLineFit {
  double w = 0.0;
  Eigen::Vector2d sum = Eigen::Vector2d::Zero();
  Eigen::Matrix2d sum_outer = Eigen::Matrix2d::Zero();

  void add(const Eigen::Vector2d& p, double weight) {
    w += weight;
    sum += weight * p;
    sum_outer += weight * p * p.transpose();
  }
  // Weighted centroid and principal direction (total least squares line).
  void line(Eigen::Vector2d& centroid, Eigen::Vector2d& direction, const Eigen::Vector2d& hint) const {
    centroid = sum / w;
    const Eigen::Matrix2d cov = sum_outer / w - centroid * centroid.transpose();
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> es(cov);
    direction = es.eigenvectors().col(1);  // largest eigenvalue
    if (direction.dot(hint) < 0.0) direction = -direction;
  }
};

Eigen::Vector2d perpendicular(const Eigen::Vector2d& d) { return {-d.y(), d.x()}; }

}  // namespace

CrossingStatus refine_crossing(const cv::Mat& strength, double radius_px, const CrossingOptions& options,
                               CrossingEstimate& estimate) noexcept {
  CrossingEstimate e = estimate;
  const int r = static_cast<int>(std::ceil(radius_px));
  const double r2 = radius_px * radius_px;
  for (int it = 0; it < options.iterations; ++it) {
    const int u0 = static_cast<int>(std::lround(e.point_px.x()));
    const int v0 = static_cast<int>(std::lround(e.point_px.y()));
    if (u0 - r < 0 || v0 - r < 0 || u0 + r >= strength.cols || v0 + r >= strength.rows) {
      return CrossingStatus::kOutsideImage;
    }
    const Eigen::Vector2d na = perpendicular(e.direction_a), nb = perpendicular(e.direction_b);
    WeightedLineFit fit_a, fit_b;
    double total = 0.0;
    for (int v = v0 - r; v <= v0 + r; ++v) {
      const float* row = strength.ptr<float>(v);
      for (int u = u0 - r; u <= u0 + r; ++u) {
        // Coordinates relative to the current estimate keep the sums well conditioned.
        const Eigen::Vector2d p(u - e.point_px.x(), v - e.point_px.y());
        if (p.squaredNorm() > r2) continue;
        const double w = static_cast<double>(row[u]) - options.weight_floor;
        if (!(w > 0.0)) continue;
        total += w;
        if (std::abs(p.dot(na)) <= std::abs(p.dot(nb))) {
          fit_a.add(p, w);
        } else {
          fit_b.add(p, w);
        }
      }
    }
    if (!(fit_a.w > 0.05 * total) || !(fit_b.w > 0.05 * total)) {
      return CrossingStatus::kTooLittleSignal;
    }
    Eigen::Vector2d ca, da, cb, db;
    fit_a.line(ca, da, e.direction_a);
    fit_b.line(cb, db, e.direction_b);
    // ca + s da = cb + t db
    Eigen::Matrix2d M;
    M.col(0) = da;
    M.col(1) = -db;
    if (std::abs(M.determinant()) < 1e-3) return CrossingStatus::kTooLittleSignal;
    const Eigen::Vector2d st = M.inverse() * (cb - ca);
    const Eigen::Vector2d step = ca + st.x() * da;  // relative to the current estimate
    if (step.norm() > radius_px) return CrossingStatus::kDiverged;
    e.point_px += step;
    e.direction_a = da;
    e.direction_b = db;
    if (step.norm() < options.converged_px) break;
  }
  estimate = e;
  return CrossingStatus::kOk;
}

}  // namespace coopnav::calibration

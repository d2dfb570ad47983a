#include "coopnav/calibration/grid_lines.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

#include <Eigen/Dense>
#include <opencv2/imgproc.hpp>

#include "coopnav/common/angles.hpp"

namespace coopnav::calibration {
namespace {

// Doubled-angle unit vector: a line's direction without its 180-degree ambiguity.
Eigen::Vector2d doubled(const ImageLine& l) { return {std::cos(2.0 * l.theta_rad), std::sin(2.0 * l.theta_rad)}; }

double angle_between_deg(const ImageLine& a, const ImageLine& b) {
  const double d = std::abs(wrap_angle(2.0 * (a.theta_rad - b.theta_rad))) / 2.0;
  return rad_to_deg(d);
}

// Offset between two lines measured at the foot of `c` on `a`.
double offset_at(const ImageLine& a, const ImageLine& b, const Eigen::Vector2d& c) {
  const Eigen::Vector2d foot = c - (a.normal().dot(c) - a.rho_px) * a.normal();
  return std::abs(b.normal().dot(foot) - b.rho_px);
}

// Flips a line's normal to agree with `reference` (rho, theta describe the same line).
ImageLine oriented(ImageLine l, const Eigen::Vector2d& reference) {
  if (l.normal().dot(reference) < 0.0) {
    l.rho_px = -l.rho_px;
    l.theta_rad = wrap_angle(l.theta_rad + kPi);
  }
  return l;
}

// Orders a family across the image along `axis`, merges duplicates closer
// than merge_gap_fraction of the median gap, drops the weakest lines down to
// `wanted`. Returns false when fewer than `wanted` remain.
bool order_family(std::vector<ImageLine> family, const Eigen::Vector2d& axis, const Eigen::Vector2d& centre,
                  std::size_t wanted, double merge_gap_fraction, std::vector<ImageLine>& out) {
  if (family.size() < wanted) return false;
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();
  for (const auto& l : family) mean += doubled(l) * l.votes;
  const double mean_theta = 0.5 * std::atan2(mean.y(), mean.x());
  Eigen::Vector2d n_ref(std::cos(mean_theta), std::sin(mean_theta));
  if (n_ref.dot(axis) < 0.0) n_ref = -n_ref;
  std::vector<std::pair<double, ImageLine>> keyed;
  for (const auto& l : family) {
    const ImageLine o = oriented(l, n_ref);
    keyed.emplace_back(o.rho_px - o.normal().dot(centre), o);  // signed offset from the centre
  }
  std::sort(keyed.begin(), keyed.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<double> gaps;
  for (std::size_t i = 1; i < keyed.size(); ++i) gaps.push_back(keyed[i].first - keyed[i - 1].first);
  if (!gaps.empty()) {
    std::vector<double> sorted = gaps;
    std::nth_element(sorted.begin(), sorted.begin() + static_cast<std::ptrdiff_t>(sorted.size() / 2), sorted.end());
    const double median_gap = sorted[sorted.size() / 2];
    std::vector<std::pair<double, ImageLine>> merged{keyed.front()};
    for (std::size_t i = 1; i < keyed.size(); ++i) {
      if (keyed[i].first - merged.back().first < merge_gap_fraction * median_gap) {
        if (keyed[i].second.votes > merged.back().second.votes) merged.back() = keyed[i];
      } else {
        merged.push_back(keyed[i]);
      }
    }
    keyed = std::move(merged);
  }
  // Spurious lines (a segment of a real line plus a crossing, a diagonal
  // through crossings) have far fewer votes than the pattern's lines: drop the
  // weakest until the pattern's count is left.
  while (keyed.size() > wanted) {
    keyed.erase(std::min_element(keyed.begin(), keyed.end(),
                                 [](const auto& a, const auto& b) { return a.second.votes < b.second.votes; }));
  }
  if (keyed.size() < wanted) return false;
  out.clear();
  for (const auto& k : keyed) out.push_back(k.second);
  return true;
}

}  // namespace

Eigen::Vector2d ImageLine::normal() const noexcept { return {std::cos(theta_rad), std::sin(theta_rad)}; }
Eigen::Vector2d ImageLine::direction() const noexcept { return {-std::sin(theta_rad), std::cos(theta_rad)}; }

bool intersect(const ImageLine& a, const ImageLine& b, Eigen::Vector2d& p) noexcept {
  Eigen::Matrix2d M;
  M.row(0) = a.normal().transpose();
  M.row(1) = b.normal().transpose();
  const double det = M.determinant();
  if (std::abs(det) < 1e-6) return false;
  p = M.inverse() * Eigen::Vector2d(a.rho_px, b.rho_px);
  return true;
}

GridLinesStatus find_grid_lines(const cv::Mat& binary, int cols, int rows, const GridLineOptions& options,
                                GridLines& out) {
  const cv::Moments m = cv::moments(binary, true);
  if (m.m00 < 10.0) return GridLinesStatus::kNoLines;
  const Eigen::Vector2d centre(m.m10 / m.m00, m.m01 / m.m00);  // the pattern's centre

  // Hough transform; OpenCV returns lines sorted by votes, strongest first.
  std::vector<cv::Vec3f> hough;
  const int min_votes = std::max(10, std::min(binary.cols, binary.rows) / 20);
  cv::HoughLines(binary, hough, options.rho_step_px, deg_to_rad(options.theta_step_deg), min_votes);
  if (hough.empty()) return GridLinesStatus::kNoLines;
  const double strongest = static_cast<double>(hough.front()[2]);

  // Greedy: keep a candidate unless it duplicates a stronger kept line.
  std::vector<ImageLine> kept;
  const std::size_t max_kept = static_cast<std::size_t>(4 * (cols + rows));
  for (const cv::Vec3f& h : hough) {
    ImageLine l{static_cast<double>(h[0]), static_cast<double>(h[1]), static_cast<double>(h[2])};
    if (l.votes < options.min_votes_fraction * strongest) break;
    const bool duplicate = std::any_of(kept.begin(), kept.end(), [&](const ImageLine& k) {
      return angle_between_deg(k, l) < options.duplicate_angle_deg &&
             offset_at(k, l, centre) < options.duplicate_distance_px;
    });
    if (!duplicate) kept.push_back(l);
    if (kept.size() >= max_kept) break;
  }

  // Two directions: 2-means on doubled angles, seeded by the strongest line
  // and the kept line most different from it.
  Eigen::Vector2d c0 = doubled(kept.front());
  Eigen::Vector2d c1 = c0;
  double farthest = -1.0;
  for (const auto& l : kept) {
    const double d = (doubled(l) - c0).squaredNorm();
    if (d > farthest) {
      farthest = d;
      c1 = doubled(l);
    }
  }
  if (farthest < 1.0) return GridLinesStatus::kFamiliesUnclear;  // all within 30 degrees
  std::vector<int> label(kept.size(), 0);
  for (int it = 0; it < 10; ++it) {
    Eigen::Vector2d s0 = Eigen::Vector2d::Zero(), s1 = Eigen::Vector2d::Zero();
    for (std::size_t i = 0; i < kept.size(); ++i) {
      const Eigen::Vector2d d = doubled(kept[i]);
      label[i] = (d - c0).squaredNorm() <= (d - c1).squaredNorm() ? 0 : 1;
      (label[i] == 0 ? s0 : s1) += d * kept[i].votes;
    }
    if (s0.norm() > 0.0) c0 = s0.normalized();
    if (s1.norm() > 0.0) c1 = s1.normalized();
  }
  std::vector<ImageLine> family[2];
  for (std::size_t i = 0; i < kept.size(); ++i) family[label[i]].push_back(kept[i]);

  // Columns are the more vertical family: its normal (theta) is closer to the u axis.
  const double theta0 = 0.5 * std::atan2(c0.y(), c0.x());
  const bool family0_is_columns = std::abs(std::cos(theta0)) >= std::abs(std::sin(theta0));
  const std::vector<ImageLine>& col_lines = family[family0_is_columns ? 0 : 1];
  const std::vector<ImageLine>& row_lines = family[family0_is_columns ? 1 : 0];
  GridLines result;
  if (!order_family(col_lines, {1.0, 0.0}, centre, static_cast<std::size_t>(cols), options.merge_gap_fraction,
                    result.columns) ||
      !order_family(row_lines, {0.0, 1.0}, centre, static_cast<std::size_t>(rows), options.merge_gap_fraction,
                    result.rows)) {
    return GridLinesStatus::kTooFewLines;
  }
  out = std::move(result);
  return GridLinesStatus::kOk;
}

}  // namespace coopnav::calibration

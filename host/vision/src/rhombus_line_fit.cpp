#include "coopnav/vision/rhombus_line_fit.hpp"

#include <algorithm>
#include <cmath>

namespace coopnav::vision {

bool intersect(const Line2d& a, const Line2d& b, Eigen::Vector2d& p) noexcept {
  const double det = a.normal.x() * b.normal.y() - a.normal.y() * b.normal.x();
  if (!(std::abs(det) >= 1e-9)) return false;
  p = Eigen::Vector2d((a.offset * b.normal.y() - b.offset * a.normal.y()) / det,
                      (a.normal.x() * b.offset - b.normal.x() * a.offset) / det);
  return true;
}

void IncrementalLineFit::add(const Eigen::Vector2d& p) noexcept {
  if (n_ == 0) origin_ = p;
  const double x = p.x() - origin_.x(), y = p.y() - origin_.y();
  ++n_;
  sx_ += x;
  sy_ += y;
  sxx_ += x * x;
  sxy_ += x * y;
  syy_ += y * y;
}

void IncrementalLineFit::central_moments(double& cxx, double& cxy, double& cyy) const noexcept {
  const double inv_n = 1.0 / n_;
  const double mx = sx_ * inv_n, my = sy_ * inv_n;
  cxx = sxx_ * inv_n - mx * mx;
  cxy = sxy_ * inv_n - mx * my;
  cyy = syy_ * inv_n - my * my;
}

Line2d IncrementalLineFit::line() const noexcept {
  Line2d l;
  if (n_ < 2) return l;
  double cxx = 0, cxy = 0, cyy = 0;
  central_moments(cxx, cxy, cyy);
  // Direction of largest scatter: angle 0.5·atan2(2 Cxy, Cxx - Cyy).
  const double angle_rad = 0.5 * std::atan2(2.0 * cxy, cxx - cyy);
  l.normal = Eigen::Vector2d(-std::sin(angle_rad), std::cos(angle_rad));
  const Eigen::Vector2d mean = origin_ + Eigen::Vector2d(sx_, sy_) / n_;
  l.offset = l.normal.dot(mean);
  return l;
}

double IncrementalLineFit::rms() const noexcept {
  if (n_ < 3) return 0.0;
  double cxx = 0, cxy = 0, cyy = 0;
  central_moments(cxx, cxy, cyy);
  const double half_trace = 0.5 * (cxx + cyy);
  const double half_diff = 0.5 * (cxx - cyy);
  const double lambda_min = half_trace - std::sqrt(half_diff * half_diff + cxy * cxy);
  return std::sqrt(std::max(lambda_min, 0.0));
}

}  // namespace coopnav::vision

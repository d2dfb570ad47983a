#include "coopnav/vision/image_line.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace coopnav::vision {

bool clip_line_to_image(double rho_px, double theta_rad, int width_px, int height_px, Eigen::Vector2d& p0,
                        Eigen::Vector2d& p1) noexcept {
  const Eigen::Vector2d n(std::cos(theta_rad), std::sin(theta_rad));
  const Eigen::Vector2d d(-n.y(), n.x());
  const Eigen::Vector2d foot = rho_px * n;  // Eq. 2.9: the point of the line nearest the origin
  // Liang-Barsky clipping of foot + t d against the rectangle.
  double t_min = -std::numeric_limits<double>::infinity();
  double t_max = std::numeric_limits<double>::infinity();
  const double lo[2] = {-0.5, -0.5};
  const double hi[2] = {width_px - 0.5, height_px - 0.5};
  for (int axis = 0; axis < 2; ++axis) {
    if (std::abs(d(axis)) < 1e-12) {
      if (foot(axis) < lo[axis] || foot(axis) > hi[axis]) return false;
      continue;
    }
    double t0 = (lo[axis] - foot(axis)) / d(axis);
    double t1 = (hi[axis] - foot(axis)) / d(axis);
    if (t0 > t1) std::swap(t0, t1);
    t_min = std::max(t_min, t0);
    t_max = std::min(t_max, t1);
  }
  if (!(t_max - t_min > 1e-9)) return false;
  p0 = foot + t_min * d;
  p1 = foot + t_max * d;
  return true;
}

}  // namespace coopnav::vision

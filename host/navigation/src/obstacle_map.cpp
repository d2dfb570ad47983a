#include "coopnav/navigation/obstacle_map.hpp"

#include <algorithm>
#include <cmath>

namespace coopnav::navigation {

bool ObstacleMap::collides(double x, double y) const noexcept {
  for (const Box& b : boxes_) {
    const double cx = std::clamp(x, b.x_min_m, b.x_max_m);
    const double cy = std::clamp(y, b.y_min_m, b.y_max_m);
    if (std::hypot(x - cx, y - cy) < robot_radius_m_) return true;
  }
  return false;
}

bool ObstacleMap::line_of_sight(double x0, double y0, double x1, double y1) const noexcept {
  // Slab test of the segment against each box.
  for (const Box& b : boxes_) {
    double t0 = 0.0, t1 = 1.0;
    const double d[2] = {x1 - x0, y1 - y0};
    const double o[2] = {x0, y0};
    const double lo[2] = {b.x_min_m, b.y_min_m};
    const double hi[2] = {b.x_max_m, b.y_max_m};
    bool hit = true;
    for (int k = 0; k < 2 && hit; ++k) {
      if (std::abs(d[k]) < 1e-12) {
        if (o[k] < lo[k] || o[k] > hi[k]) hit = false;
      } else {
        double ta = (lo[k] - o[k]) / d[k], tb = (hi[k] - o[k]) / d[k];
        if (ta > tb) std::swap(ta, tb);
        t0 = std::max(t0, ta);
        t1 = std::min(t1, tb);
        if (t0 > t1) hit = false;
      }
    }
    if (hit) return false;
  }
  return true;
}

bool ObstacleMap::segment_free(double x0, double y0, double x1, double y1, double step_m) const noexcept {
  if (boxes_.empty()) return true;
  const double length = std::hypot(x1 - x0, y1 - y0);
  const int n = std::clamp(static_cast<int>(std::ceil(length / std::max(step_m, 1e-3))), 1, kMaxSamples - 1);
  for (int i = 0; i <= n; ++i) {
    const double t = static_cast<double>(i) / n;
    if (collides(x0 + t * (x1 - x0), y0 + t * (y1 - y0))) return false;
  }
  return true;
}

}  // namespace coopnav::navigation

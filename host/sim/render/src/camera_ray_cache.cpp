// Per-camera sub-sample rays; see camera_ray_cache.hpp.
#include "coopnav/sim/camera_ray_cache.hpp"

#include <algorithm>
#include <limits>
#include <stdexcept>
#include <string>

#include <Eigen/Core>

namespace coopnav::sim {

CornerRays corner_rays(const CameraIntrinsics& k) {
  CornerRays c;
  c.stride = k.width_px + 1;
  const std::size_t count = static_cast<std::size_t>(c.stride) * static_cast<std::size_t>(k.height_px + 1);
  c.x.resize(count);
  c.y.resize(count);
  for (int v = 0; v <= k.height_px; ++v) {
    for (int u = 0; u <= k.width_px; ++u) {
      const Eigen::Vector3d ray = unproject(k, Eigen::Vector2d(u - 0.5, v - 0.5));
      const std::size_t i =
          static_cast<std::size_t>(v) * static_cast<std::size_t>(c.stride) + static_cast<std::size_t>(u);
      c.x[i] = ray.x();
      c.y[i] = ray.y();
    }
  }
  return c;
}

CameraRayCache::CameraRayCache(const CameraIntrinsics& k, int supersample) : k_(k), n_(supersample) {
  if (k.width_px <= 0 || k.height_px <= 0 || supersample < 1) {
    throw std::invalid_argument(
        "camera ray cache: image size and supersample must be positive (width_px=" + std::to_string(k.width_px) +
        ", height_px=" + std::to_string(k.height_px) + ", supersample=" + std::to_string(supersample) + ")");
  }
  const CornerRays corners = corner_rays(k);
  rays64_.create(k.height_px * n_, k.width_px * n_, CV_64FC2);
  for (int v = 0; v < k.height_px; ++v) {
    for (int sy = 0; sy < n_; ++sy) {
      auto* row = rays64_.ptr<cv::Vec2d>(v * n_ + sy);
      for (int u = 0; u < k.width_px; ++u) {
        for (int sx = 0; sx < n_; ++sx) {
          cv::Vec2d& r = row[u * n_ + sx];
          sub_sample_ray(corners, u, v, sx, sy, n_, r[0], r[1]);
        }
      }
    }
  }
  rays64_.convertTo(rays32_, CV_32FC2);

  const double inf = std::numeric_limits<double>::infinity();
  col_x_min_.assign(static_cast<std::size_t>(rays64_.cols), inf);
  col_x_max_.assign(static_cast<std::size_t>(rays64_.cols), -inf);
  row_y_min_.assign(static_cast<std::size_t>(rays64_.rows), inf);
  row_y_max_.assign(static_cast<std::size_t>(rays64_.rows), -inf);
  for (int r = 0; r < rays64_.rows; ++r) {
    const auto* row = rays64_.ptr<cv::Vec2d>(r);
    const auto ri = static_cast<std::size_t>(r);
    for (int c = 0; c < rays64_.cols; ++c) {
      const auto ci = static_cast<std::size_t>(c);
      col_x_min_[ci] = std::min(col_x_min_[ci], row[c][0]);
      col_x_max_[ci] = std::max(col_x_max_[ci], row[c][0]);
      row_y_min_[ri] = std::min(row_y_min_[ri], row[c][1]);
      row_y_max_[ri] = std::max(row_y_max_[ri], row[c][1]);
    }
  }
  x_min_ = *std::min_element(col_x_min_.begin(), col_x_min_.end());
  x_max_ = *std::max_element(col_x_max_.begin(), col_x_max_.end());
  y_min_ = *std::min_element(row_y_min_.begin(), row_y_min_.end());
  y_max_ = *std::max_element(row_y_max_.begin(), row_y_max_.end());
}

bool CameraRayCache::sample_box(double x_min, double x_max, double y_min, double y_max, cv::Rect& box) const noexcept {
  int c0 = -1, c1 = -1, r0 = -1, r1 = -1;
  for (std::size_t c = 0; c < col_x_min_.size(); ++c) {
    if (col_x_max_[c] >= x_min && col_x_min_[c] <= x_max) {
      if (c0 < 0) c0 = static_cast<int>(c);
      c1 = static_cast<int>(c);
    }
  }
  for (std::size_t r = 0; r < row_y_min_.size(); ++r) {
    if (row_y_max_[r] >= y_min && row_y_min_[r] <= y_max) {
      if (r0 < 0) r0 = static_cast<int>(r);
      r1 = static_cast<int>(r);
    }
  }
  if (c0 < 0 || r0 < 0) {
    box = cv::Rect();
    return false;
  }
  box = cv::Rect(c0, r0, c1 - c0 + 1, r1 - r0 + 1);
  return true;
}

}  // namespace coopnav::sim

// coopnav/sim/camera_ray_cache.hpp — the sub-sample rays of one camera,
// computed once (intrinsics + supersample N) instead of every frame.
//
// Ray of a sub-sample: the unit-depth ray (x/z, y/z, 1) in the camera frame
// with the lens distortion removed. As in sim::render (scene_renderer.hpp),
// coopnav::unproject runs only at the pixel corners (u - 0.5, v - 0.5) and the
// N x N sub-sample rays of a pixel interpolate its four corner rays
// bilinearly at the sub-sample centres (sx + 0.5) / N, (sy + 0.5) / N: exact
// for an undistorted camera, under 0.02 px off (unproject's own fixed
// iterations included) on a strongly distorted lens (k1 = -0.3). Both use
// sub_sample_ray() below, so the cache and the reference renderer cast
// bit-identical rays.
//
// Sample grid: (width * N) x (height * N); sample (column U, row V) is
// sub-sample (U mod N, V mod N) of pixel (U / N, V / N), i.e. the image at N
// times the resolution, so cv::resize(INTER_AREA) by 1/N averages each pixel's
// N x N sub-samples.
//
// Memory: 24 bytes per sample (the rays as CV_64FC2 and CV_32FC2) plus two
// doubles per sample column and row: 1.8 MiB for 160x120 at N = 2. Built once
// (O(samples), allocates, throws std::invalid_argument on a non-positive size
// or N); the accessors are O(1) and sample_box() is O(columns + rows),
// allocation free, noexcept.
#pragma once

#include <cstddef>
#include <vector>

#include <opencv2/core.hpp>

#include "coopnav/common/camera_model.hpp"

namespace coopnav::sim {

// Unit-depth rays (x/z, y/z) through the pixel corners (u - 0.5, v - 0.5),
// u = 0..width, v = 0..height, distortion removed by coopnav::unproject.
struct CornerRays {
  int stride = 0;  // width + 1
  std::vector<double> x, y;
};
CornerRays corner_rays(const CameraIntrinsics& k);

// Ray (x/z, y/z) of sub-sample (sx, sy) of the N x N grid of pixel (u, v).
inline void sub_sample_ray(const CornerRays& c, int u, int v, int sx, int sy, int n, double& rx, double& ry) noexcept {
  const std::size_t i00 =
      static_cast<std::size_t>(v) * static_cast<std::size_t>(c.stride) + static_cast<std::size_t>(u);
  const std::size_t i10 = i00 + 1, i01 = i00 + static_cast<std::size_t>(c.stride), i11 = i01 + 1;
  const double fy = (sy + 0.5) / n;  // sub-sample centres on a regular N x N grid
  const double fx = (sx + 0.5) / n;
  const double w00 = (1 - fx) * (1 - fy), w10 = fx * (1 - fy), w01 = (1 - fx) * fy, w11 = fx * fy;
  rx = w00 * c.x[i00] + w10 * c.x[i10] + w01 * c.x[i01] + w11 * c.x[i11];
  ry = w00 * c.y[i00] + w10 * c.y[i10] + w01 * c.y[i01] + w11 * c.y[i11];
}

class CameraRayCache {
 public:
  CameraRayCache(const CameraIntrinsics& k, int supersample);

  const CameraIntrinsics& intrinsics() const noexcept { return k_; }
  int supersample() const noexcept { return n_; }
  int sample_cols() const noexcept { return rays64_.cols; }
  int sample_rows() const noexcept { return rays64_.rows; }
  // (x/z, y/z) of every sample: CV_64FC2 (the reference's doubles) and the
  // same rounded to CV_32FC2 (for OpenCV's vectorised per-sample arithmetic).
  const cv::Mat& rays64() const noexcept { return rays64_; }
  const cv::Mat& rays32() const noexcept { return rays32_; }

  // The smallest rectangle of samples holding every sample whose ray has
  // x/z in [x_min, x_max] and y/z in [y_min, y_max] (conservative for any
  // distortion: it uses each sample column's x/z range and each sample row's
  // y/z range). False (box empty) when no sample can be in the range.
  bool sample_box(double x_min, double x_max, double y_min, double y_max, cv::Rect& box) const noexcept;
  // Range of x/z and y/z over all samples.
  void normalised_extent(double& x_min, double& x_max, double& y_min, double& y_max) const noexcept {
    x_min = x_min_;
    x_max = x_max_;
    y_min = y_min_;
    y_max = y_max_;
  }

 private:
  CameraIntrinsics k_;
  int n_;
  cv::Mat rays64_, rays32_;
  std::vector<double> col_x_min_, col_x_max_;             // per sample column: range of x/z over its rows
  std::vector<double> row_y_min_, row_y_max_;             // per sample row: range of y/z over its columns
  double x_min_ = 0, x_max_ = 0, y_min_ = 0, y_max_ = 0;  // over all samples
};

}  // namespace coopnav::sim

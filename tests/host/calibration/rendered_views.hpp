// Rendered calibration views with known truth, for the detector and
// OpenCV-comparison tests.
#pragma once

#include <algorithm>
#include <cmath>
#include <vector>

#include <opencv2/core.hpp>

#include "calibration_fixtures.hpp"

namespace calib_test {

struct RenderedView {
  Eigen::Isometry3d T_camera_pattern;
  cv::Mat gray;
  std::vector<Eigen::Vector2d> truth_px;  // true image positions of the pattern points
};

// Mild blur and noise, like a webcam in good light. 2 x 2 supersampling
// keeps the renders affordable under the sanitizers (~2 s each).
inline coopnav::sim::RenderOptions webcamLook(unsigned seed) {
  coopnav::sim::RenderOptions o;
  o.supersample = 2;
  o.blur_sigma_px = 0.6;
  o.noise_sigma_gray_levels = 2.0;
  o.noise_seed = seed;
  o.gray_output = true;
  return o;
}

inline std::vector<RenderedView> renderViews(const coopnav::CameraIntrinsics& k, const coopnav::sim::ScenePlane& plane,
                                             const std::vector<Eigen::Vector2d>& points, int count, unsigned seed) {
  coopnav::sim::ViewPoseOptions o;
  o.count = count;
  o.seed = seed;
  std::vector<RenderedView> views;
  for (const auto& T : coopnav::sim::generate_view_poses(k, plane.bounds, o)) {
    RenderedView v;
    v.T_camera_pattern = T;
    coopnav::sim::render_pattern_view(k, plane, T, webcamLook(seed + static_cast<unsigned>(views.size())), v.gray);
    v.truth_px = coopnav::sim::project_pattern_points(k, T, points);
    views.push_back(std::move(v));
  }
  return views;
}

inline double rmsError(const std::vector<Eigen::Vector2d>& a, const std::vector<Eigen::Vector2d>& b) {
  double s = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) s += (a[i] - b[i]).squaredNorm();
  return std::sqrt(s / static_cast<double>(a.size()));
}

inline double maxError(const std::vector<Eigen::Vector2d>& a, const std::vector<Eigen::Vector2d>& b) {
  double m = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) m = std::max(m, (a[i] - b[i]).norm());
  return m;
}

}  // namespace calib_test

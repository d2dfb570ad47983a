// Shared fixtures of the calibration tests: a truth camera, synthetic views
// (projected points) and rendered views (images) with known truth.
#pragma once

#include <random>
#include <vector>

#include <Eigen/Geometry>

#include "coopnav/calibration/planar_view.hpp"
#include "coopnav/calibration/reference_camera.hpp"
#include "coopnav/common/camera_model.hpp"
#include "coopnav/sim/pattern_renderer.hpp"

namespace calib_test {

// A 640 x 480 webcam-like camera with moderate barrel distortion.
inline coopnav::CameraIntrinsics truthCamera() { return coopnav::calibration::reference_webcam_640x480(); }

inline coopnav::CameraIntrinsics withoutDistortion(coopnav::CameraIntrinsics k) {
  k.k1 = k.k2 = k.p1 = k.p2 = k.k3 = 0.0;
  return k;
}

inline coopnav::sim::LineGridPattern thesisPattern() { return {}; }  // 9 x 9 lines, 2 cm

inline std::vector<Eigen::Isometry3d> viewPoses(const coopnav::CameraIntrinsics& k, int count, unsigned seed = 7) {
  coopnav::sim::ViewPoseOptions o;
  o.count = count;
  o.seed = seed;
  return coopnav::sim::generate_view_poses(k, coopnav::sim::make_line_grid_plane(thesisPattern()).bounds, o);
}

// Exact projections of the thesis pattern's crossings, plus Gaussian pixel noise.
inline std::vector<coopnav::calibration::PlanarView> syntheticViews(const coopnav::CameraIntrinsics& k,
                                                                    const std::vector<Eigen::Isometry3d>& poses,
                                                                    double noise_px = 0.0, unsigned seed = 3) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> noise(0.0, noise_px > 0.0 ? noise_px : 1.0);
  const std::vector<Eigen::Vector2d> xy = coopnav::sim::line_grid_points(thesisPattern());
  std::vector<coopnav::calibration::PlanarView> views;
  for (const auto& T : poses) {
    coopnav::calibration::PlanarView v;
    v.pattern_xy_m = xy;
    v.image_px = coopnav::sim::project_pattern_points(k, T, xy);
    if (noise_px > 0.0) {
      for (auto& p : v.image_px) p += Eigen::Vector2d(noise(rng), noise(rng));
    }
    views.push_back(std::move(v));
  }
  return views;
}

}  // namespace calib_test

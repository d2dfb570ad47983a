// coopnav/calibration/planar_view.hpp — one view of a planar calibration
// pattern: the pattern's points (on its plane z = 0, metres) and where they
// were found in the image (pixels), index for index.
//
// Plain data; not real-time code (std::vector). Memory: 32 bytes per point.
#pragma once

#include <vector>

#include <Eigen/Core>

namespace coopnav::calibration {

struct PlanarView {
  std::vector<Eigen::Vector2d> pattern_xy_m;  // (x, y) on the pattern plane, z = 0
  std::vector<Eigen::Vector2d> image_px;      // (u, v), same order and size
};

}  // namespace coopnav::calibration

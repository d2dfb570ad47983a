// coopnav/sim/flat_patch.hpp — a bounded planar patch whose shade is one of a
// few fixed kinds (uniform colour, rhombus on a card) instead of a callback,
// so the fast camera renderer (camera_frame_renderer.hpp) shades it inline.
// to_scene_plane() turns it into a ScenePlane for the reference renderer
// (sim::render) with the very same colour function, patch_colour().
//
// Used for the world's box faces, the humanoid's back and its marker card
// (marker_renderer.hpp). patch_colour() is O(1), noexcept, allocation free;
// to_scene_plane() allocates (std::function).
#pragma once

#include <cmath>
#include <cstdint>

#include <Eigen/Geometry>
#include <opencv2/core.hpp>

#include "coopnav/sim/scene_renderer.hpp"

namespace coopnav::sim {

struct FlatPatch {
  enum class Shade : std::uint8_t {
    kUniform,  // bgr everywhere
    kRhombus,  // inside_bgr where |x| / half_w_m + |y| / half_h_m <= 1, bgr (the card) elsewhere
  };
  // The patch is plane z = 0 of T_world_patch, visible from both sides,
  // within `bounds` (plane coordinates, metres; must be finite).
  Eigen::Isometry3d T_world_patch = Eigen::Isometry3d::Identity();
  PlaneBounds bounds = PlaneBounds::rectangle(0.0, 0.0, 0.0, 0.0);
  Shade shade = Shade::kUniform;
  cv::Vec3f bgr{0.0f, 0.0f, 0.0f};         // BGR in [0, 1]
  cv::Vec3f inside_bgr{0.0f, 0.0f, 0.0f};  // kRhombus only
  double half_w_m = 0.0, half_h_m = 0.0;   // kRhombus: half diagonals along plane x and y
};

// Colour of the patch at plane coordinates (x_m, y_m) (inside its bounds).
inline cv::Vec3f patch_colour(const FlatPatch& p, double x_m, double y_m) noexcept {
  if (p.shade == FlatPatch::Shade::kRhombus && std::abs(x_m) / p.half_w_m + std::abs(y_m) / p.half_h_m <= 1.0) {
    return p.inside_bgr;
  }
  return p.bgr;
}

// The same patch as a ScenePlane (shade = patch_colour) for sim::render.
ScenePlane to_scene_plane(const FlatPatch& p);

}  // namespace coopnav::sim

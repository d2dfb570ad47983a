// Flat patches as scene planes; see flat_patch.hpp.
#include "coopnav/sim/flat_patch.hpp"

namespace coopnav::sim {

ScenePlane to_scene_plane(const FlatPatch& p) {
  ScenePlane plane;
  plane.T_world_plane = p.T_world_patch;
  plane.bounds = p.bounds;
  plane.shade = [p](double x_m, double y_m) { return patch_colour(p, x_m, y_m); };
  return plane;
}

}  // namespace coopnav::sim

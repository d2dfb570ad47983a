// coopnav/sim/floor_renderer.hpp — the tiled floor as a shade on the scene
// renderer: a uniform tile colour crossed by joint lines of configurable width
// and colour (contrast), each given in the world frame as
// rho = x cos(alpha) + y sin(alpha) (Eq. 2.9 / 3.18 written on the floor).
//
// NOT real-time code (builds std::vector / std::function; test and simulation
// tool). The shade function costs O(lines) per call and does not allocate.
#pragma once

#include <vector>

#include "coopnav/sim/scene_renderer.hpp"

namespace coopnav::sim {

// A straight line on the floor (world frame): rho_m = x cos(alpha) + y sin(alpha).
struct FloorLine {
  double rho_m = 0.0;
  double alpha_rad = 0.0;
};

// The light on the floor, a factor on the appearance's colours (1 = as
// given; the default lights the floor evenly): falling off by
// gradient_per_m per metre along gradient_rad (from the world origin, never
// above 1 or below min_light), and a shadow over the half-plane
// x cos(shadow_alpha) + y sin(shadow_alpha) > shadow_rho_m (a floor line's
// form, Eq. 2.9) where the light is shadow_light times that. O(1).
struct FloorLighting {
  double gradient_per_m = 0.0;
  double gradient_rad = 0.0;
  double min_light = 0.1;
  bool shadow = false;
  double shadow_rho_m = 0.0;
  double shadow_alpha_rad = 0.0;
  double shadow_light = 1.0;
  bool even() const noexcept { return gradient_per_m == 0.0 && (!shadow || shadow_light == 1.0); }
  double at(double x_m, double y_m) const noexcept;
};

struct FloorAppearance {
  double line_width_m = 0.01;               // full width of a joint, centred on the line
  cv::Vec3f tile_bgr{0.85f, 0.85f, 0.85f};  // tile colour, BGR in [0, 1]
  cv::Vec3f line_bgr{0.15f, 0.15f, 0.15f};  // joint colour, BGR in [0, 1]
  FloorLighting lighting{};
};

// A regular grid of lines, the `floor.grid` of the scenario file. The grid
// frame has its origin at (origin_x_m, origin_y_m) and is rotated by
// rotation_rad (CCW) from the world; it holds count_x lines x_grid = i * spacing_x_m
// and count_y lines y_grid = j * spacing_y_m (i, j = 0, 1, ...).
struct FloorGrid {
  double spacing_x_m = 1.0;
  double spacing_y_m = 1.0;
  int count_x = 0;
  int count_y = 0;
  double origin_x_m = 0.0;
  double origin_y_m = 0.0;
  double rotation_rad = 0.0;
};

// Canonical form of a line: rho_m >= 0 and alpha_rad in (-pi, pi] (a line with
// rho = 0 keeps alpha in (-pi/2, pi/2]). Constant time, no allocation.
FloorLine canonical_line(FloorLine line) noexcept;

// The lines of a grid, in canonical form: count_x lines then count_y lines.
std::vector<FloorLine> grid_lines(const FloorGrid& grid);

// Shade of the floor plane (plane coordinates = world x, y): line_bgr within
// line_width_m / 2 of any line, tile_bgr elsewhere.
ShadeFn make_floor_shade(std::vector<FloorLine> lines, const FloorAppearance& appearance);

// The floor as an unbounded scene plane at z = 0 of the world.
ScenePlane make_floor_plane(std::vector<FloorLine> lines, const FloorAppearance& appearance);

// A scene holding only the floor (background: black, seen above the horizon).
Scene make_floor_scene(std::vector<FloorLine> lines, const FloorAppearance& appearance);

}  // namespace coopnav::sim

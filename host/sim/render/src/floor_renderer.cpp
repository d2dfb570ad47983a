#include "coopnav/sim/floor_renderer.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

#include "coopnav/common/angles.hpp"

namespace coopnav::sim {

FloorLine canonical_line(FloorLine line) noexcept {
  if (line.rho_m < 0.0) {
    line.rho_m = -line.rho_m;
    line.alpha_rad += kPi;
  }
  line.alpha_rad = wrap_angle(line.alpha_rad);
  if (line.rho_m == 0.0 && (line.alpha_rad > kPi / 2.0 || line.alpha_rad <= -kPi / 2.0)) {
    line.alpha_rad = wrap_angle(line.alpha_rad + kPi);
  }
  return line;
}

std::vector<FloorLine> grid_lines(const FloorGrid& grid) {
  std::vector<FloorLine> lines;
  lines.reserve(static_cast<std::size_t>(std::max(0, grid.count_x) + std::max(0, grid.count_y)));
  const double c = std::cos(grid.rotation_rad), s = std::sin(grid.rotation_rad);
  // Grid axes in the world: e_x = (c, s), e_y = (-s, c). The line x_grid = d has
  // normal e_x and rho = origin . e_x + d; likewise for y_grid with e_y.
  const double origin_on_x = grid.origin_x_m * c + grid.origin_y_m * s;
  const double origin_on_y = -grid.origin_x_m * s + grid.origin_y_m * c;
  for (int i = 0; i < grid.count_x; ++i) {
    lines.push_back(canonical_line({origin_on_x + i * grid.spacing_x_m, grid.rotation_rad}));
  }
  for (int j = 0; j < grid.count_y; ++j) {
    lines.push_back(canonical_line({origin_on_y + j * grid.spacing_y_m, grid.rotation_rad + kPi / 2.0}));
  }
  return lines;
}

double FloorLighting::at(double x_m, double y_m) const noexcept {
  const double along = x_m * std::cos(gradient_rad) + y_m * std::sin(gradient_rad);
  double light = std::clamp(1.0 - gradient_per_m * along, min_light, 1.0);
  if (shadow && x_m * std::cos(shadow_alpha_rad) + y_m * std::sin(shadow_alpha_rad) > shadow_rho_m) {
    light *= shadow_light;
  }
  return light;
}

ShadeFn make_floor_shade(std::vector<FloorLine> lines, const FloorAppearance& appearance) {
  struct Normal {
    double cos_a, sin_a, rho_m;
  };
  std::vector<Normal> normals;
  normals.reserve(lines.size());
  for (const FloorLine& l : lines) {
    normals.push_back({std::cos(l.alpha_rad), std::sin(l.alpha_rad), l.rho_m});
  }
  const double half_width_m = 0.5 * appearance.line_width_m;
  return [normals = std::move(normals), half_width_m, tile = appearance.tile_bgr, joint = appearance.line_bgr,
          lighting = appearance.lighting](double x_m, double y_m) -> cv::Vec3f {
    const float light = lighting.even() ? 1.0F : static_cast<float>(lighting.at(x_m, y_m));
    for (const Normal& n : normals) {
      // Eq. 2.9: signed distance of (x, y) from the line.
      if (std::abs(x_m * n.cos_a + y_m * n.sin_a - n.rho_m) <= half_width_m) return joint * light;
    }
    return tile * light;
  };
}

ScenePlane make_floor_plane(std::vector<FloorLine> lines, const FloorAppearance& appearance) {
  ScenePlane plane;
  plane.T_world_plane = Eigen::Isometry3d::Identity();
  plane.bounds = PlaneBounds::unbounded();
  plane.shade = make_floor_shade(std::move(lines), appearance);
  return plane;
}

Scene make_floor_scene(std::vector<FloorLine> lines, const FloorAppearance& appearance) {
  Scene scene;
  scene.planes.push_back(make_floor_plane(std::move(lines), appearance));
  scene.background_bgr = cv::Vec3f(0.0f, 0.0f, 0.0f);
  return scene;
}

}  // namespace coopnav::sim

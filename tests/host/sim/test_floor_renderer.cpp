// Floor renderer: joint lines where Eq. 2.9 puts them, grid lines, canonical form.
#include <CppUTest/TestHarness.h>

#include "coopnav/common/angles.hpp"
#include "coopnav/sim/floor_renderer.hpp"

namespace {

using coopnav::deg_to_rad;
using coopnav::kPi;
using coopnav::sim::canonical_line;
using coopnav::sim::FloorAppearance;
using coopnav::sim::FloorGrid;
using coopnav::sim::FloorLine;

constexpr double kTol = 1e-12;

}  // namespace

TEST_GROUP(FloorRenderer){};

TEST(FloorRenderer, ShadeIsJointColourWithinHalfWidthOfALineAndTileElsewhere) {
  FloorAppearance a;
  a.line_width_m = 0.02;
  const FloorLine diagonal{1.0, deg_to_rad(30.0)};
  const auto shade = coopnav::sim::make_floor_shade({diagonal}, a);
  const double c = std::cos(diagonal.alpha_rad), s = std::sin(diagonal.alpha_rad);
  // Points at distance d from the line along its normal: (rho + d) * (c, s).
  auto at_distance = [&](double d) { return shade((1.0 + d) * c, (1.0 + d) * s); };
  CHECK(at_distance(0.0) == a.line_bgr);
  CHECK(at_distance(0.0099) == a.line_bgr);
  CHECK(at_distance(-0.0099) == a.line_bgr);
  CHECK(at_distance(0.0101) == a.tile_bgr);
  CHECK(at_distance(-0.0101) == a.tile_bgr);
}

TEST(FloorRenderer, RenderedJointHasItsWidthInPixels) {
  // Camera 1 m above the floor looking down, f = 200 px: a 5 cm joint is 10 px wide.
  coopnav::CameraIntrinsics k;
  k.fx = k.fy = 200.0;
  k.cx = 79.5;
  k.cy = 59.5;
  k.width_px = 160;
  k.height_px = 120;
  Eigen::Isometry3d T_world_camera = Eigen::Isometry3d::Identity();
  Eigen::Matrix3d R;
  R << 1, 0, 0, 0, -1, 0, 0, 0, -1;
  T_world_camera.linear() = R;
  T_world_camera.translation() = Eigen::Vector3d(0, 0, 1.0);
  FloorAppearance a;
  a.line_width_m = 0.05;
  a.tile_bgr = cv::Vec3f(1, 1, 1);
  a.line_bgr = cv::Vec3f(0, 0, 0);
  const double line_x_m = 0.1;  // images centred on u = 79.5 + 20 = 99.5
  coopnav::sim::RenderOptions o;
  o.gray_output = true;
  cv::Mat img;
  coopnav::sim::render(k, T_world_camera, coopnav::sim::make_floor_scene({{line_x_m, 0.0}}, a), o, img);
  int dark_columns = 0;
  for (int u = 0; u < k.width_px; ++u) dark_columns += img.at<std::uint8_t>(60, u) < 128 ? 1 : 0;
  LONGS_EQUAL(10, dark_columns);
  LONGS_EQUAL(0, img.at<std::uint8_t>(60, 95));
  LONGS_EQUAL(0, img.at<std::uint8_t>(60, 104));
  LONGS_EQUAL(255, img.at<std::uint8_t>(60, 94));
  LONGS_EQUAL(255, img.at<std::uint8_t>(60, 105));
}

TEST(FloorRenderer, CanonicalLineHasNonNegativeRhoAndWrappedAlpha) {
  const FloorLine a = canonical_line({-2.0, deg_to_rad(10.0)});
  DOUBLES_EQUAL(2.0, a.rho_m, kTol);
  DOUBLES_EQUAL(deg_to_rad(-170.0), a.alpha_rad, kTol);
  const FloorLine b = canonical_line({0.5, deg_to_rad(370.0)});
  DOUBLES_EQUAL(deg_to_rad(10.0), b.alpha_rad, kTol);
  const FloorLine through_origin = canonical_line({0.0, deg_to_rad(135.0)});
  DOUBLES_EQUAL(deg_to_rad(-45.0), through_origin.alpha_rad, kTol);
}

TEST(FloorRenderer, GridLinesOfTheThesisFloor) {
  // Fig. 3.5: lines at x = 1.08, 2.16, 3.24 m and y = 0.98, 1.96, 2.94 m.
  FloorGrid g;
  g.spacing_x_m = 1.08;
  g.spacing_y_m = 0.98;
  g.count_x = 3;
  g.count_y = 3;
  g.origin_x_m = 1.08;
  g.origin_y_m = 0.98;
  const auto lines = coopnav::sim::grid_lines(g);
  LONGS_EQUAL(6, lines.size());
  DOUBLES_EQUAL(3.24, lines[2].rho_m, kTol);
  DOUBLES_EQUAL(0.0, lines[2].alpha_rad, kTol);
  DOUBLES_EQUAL(2.94, lines[5].rho_m, kTol);
  DOUBLES_EQUAL(kPi / 2.0, lines[5].alpha_rad, kTol);
}

TEST(FloorRenderer, RotatedGridLinesPassThroughTheRotatedGridPoints) {
  FloorGrid g;
  g.spacing_x_m = 0.5;
  g.spacing_y_m = 0.7;
  g.count_x = 2;
  g.count_y = 2;
  g.origin_x_m = -1.0;
  g.origin_y_m = 2.0;
  g.rotation_rad = deg_to_rad(25.0);
  const auto lines = coopnav::sim::grid_lines(g);
  const double c = std::cos(g.rotation_rad), s = std::sin(g.rotation_rad);
  // Grid point (i * sx, j * sy) in the world lies on x-line i and y-line j.
  for (int i = 0; i < 2; ++i) {
    for (int j = 0; j < 2; ++j) {
      const double gx = i * g.spacing_x_m, gy = j * g.spacing_y_m;
      const double x = g.origin_x_m + c * gx - s * gy, y = g.origin_y_m + s * gx + c * gy;
      const FloorLine& lx = lines[static_cast<std::size_t>(i)];
      const FloorLine& ly = lines[static_cast<std::size_t>(2 + j)];
      DOUBLES_EQUAL(lx.rho_m, x * std::cos(lx.alpha_rad) + y * std::sin(lx.alpha_rad), 1e-12);
      DOUBLES_EQUAL(ly.rho_m, x * std::cos(ly.alpha_rad) + y * std::sin(ly.alpha_rad), 1e-12);
      CHECK(lx.rho_m >= 0.0);
      CHECK(ly.rho_m >= 0.0);
    }
  }
}

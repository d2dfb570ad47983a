#include <CppUTest/TestHarness.h>

#include <cmath>

#include "coopnav/common/angles.hpp"
#include "coopnav/sim/pattern_renderer.hpp"

using namespace coopnav::sim;

namespace {

coopnav::CameraIntrinsics camera() {
  coopnav::CameraIntrinsics k;
  k.fx = 520;
  k.fy = 515;
  k.cx = 322.5;
  k.cy = 236;
  k.k1 = -0.12;
  k.k2 = 0.03;
  k.width_px = 640;
  k.height_px = 480;
  return k;
}

double gray(const cv::Vec3f& c) {
  return (static_cast<double>(c[0]) + static_cast<double>(c[1]) + static_cast<double>(c[2])) / 3.0;
}

}  // namespace

TEST_GROUP(PatternRenderer){};

TEST(PatternRenderer, LineGridIsInkOnTheLinesAndBoardBetweenThem) {
  const LineGridPattern p{};  // 9 x 9 lines, 2 cm apart, 1.5 mm wide
  const ScenePlane plane = make_line_grid_plane(p);
  DOUBLES_EQUAL(gray(p.ink_bgr), gray(plane.shade(0.04, 0.013)), 1e-6);     // on vertical line 2
  DOUBLES_EQUAL(gray(p.ink_bgr), gray(plane.shade(0.0111, 0.16)), 1e-6);    // on horizontal line 8
  DOUBLES_EQUAL(gray(p.board_bgr), gray(plane.shade(0.01, 0.01)), 1e-6);    // between lines
  DOUBLES_EQUAL(gray(p.board_bgr), gray(plane.shade(0.0408, 0.01)), 1e-6);  // just off a line's edge
  DOUBLES_EQUAL(gray(p.ink_bgr), gray(plane.shade(0.08, -0.009)), 1e-6);    // overhang past row 0
  DOUBLES_EQUAL(gray(p.board_bgr), gray(plane.shade(0.08, -0.011)), 1e-6);  // beyond the overhang
  CHECK(plane.bounds.contains(-0.029, 0.189));
  CHECK_FALSE(plane.bounds.contains(-0.031, 0.0));
}

TEST(PatternRenderer, ChessboardSquaresAlternateAroundEachInnerCorner) {
  const ChessboardPattern p{};
  const ScenePlane plane = make_chessboard_plane(p);
  const double e = 0.001;
  const double a = gray(plane.shade(e, e)), b = gray(plane.shade(-e, e));
  CHECK(std::abs(a - b) > 0.5);
  DOUBLES_EQUAL(a, gray(plane.shade(-e, -e)), 1e-6);
  DOUBLES_EQUAL(b, gray(plane.shade(e, -e)), 1e-6);
  DOUBLES_EQUAL(gray(p.light_bgr), gray(plane.shade(-0.03, 0.05)), 1e-6);  // white border
  LONGS_EQUAL(54, chessboard_points(p).size());
  DOUBLES_EQUAL(8 * p.square_m, chessboard_points(p).back().x(), 1e-12);
}

TEST(PatternRenderer, ViewPosesKeepTheBoardInsideTheImageAtTheRequestedTilt) {
  ViewPoseOptions o;
  o.count = 8;
  const ScenePlane plane = make_line_grid_plane(LineGridPattern{});
  const auto poses = generate_view_poses(camera(), plane.bounds, o);
  LONGS_EQUAL(8, poses.size());
  for (const auto& T : poses) {
    const double tilt_deg = coopnav::rad_to_deg(std::acos(T.linear()(2, 2)));
    CHECK(tilt_deg >= o.min_tilt_deg - 1e-9 && tilt_deg <= o.max_tilt_deg + 1e-9);
    for (const double x : {plane.bounds.x_min_m, plane.bounds.x_max_m}) {
      for (const double y : {plane.bounds.y_min_m, plane.bounds.y_max_m}) {
        Eigen::Vector2d uv;
        CHECK(coopnav::project(camera(), T * Eigen::Vector3d(x, y, 0), uv));
        CHECK(uv.x() >= o.border_px && uv.x() <= 639 - o.border_px);
        CHECK(uv.y() >= o.border_px && uv.y() <= 479 - o.border_px);
      }
    }
  }
}

TEST(PatternRenderer, ViewPosesAreTheSameForTheSameSeed) {
  ViewPoseOptions o;
  o.count = 3;
  const auto bounds = make_line_grid_plane(LineGridPattern{}).bounds;
  const auto a = generate_view_poses(camera(), bounds, o);
  const auto b = generate_view_poses(camera(), bounds, o);
  o.seed = 2;
  const auto c = generate_view_poses(camera(), bounds, o);
  CHECK(a[1].isApprox(b[1], 0.0));
  CHECK_FALSE(a[1].isApprox(c[1], 1e-6));
}

TEST(PatternRenderer, RenderedCrossingsAreDarkWhereTheTruthProjectsThem) {
  const LineGridPattern p{};
  const ScenePlane plane = make_line_grid_plane(p);
  ViewPoseOptions o;
  o.count = 1;
  const Eigen::Isometry3d T = generate_view_poses(camera(), plane.bounds, o).front();
  RenderOptions r;
  r.supersample = 2;
  r.gray_output = true;
  cv::Mat img;
  render_pattern_view(camera(), plane, T, r, img);
  const auto uv = project_pattern_points(camera(), T, line_grid_points(p));
  for (const std::size_t i : {std::size_t{0}, std::size_t{40}, std::size_t{80}}) {
    const int u = static_cast<int>(std::lround(uv[i].x())), v = static_cast<int>(std::lround(uv[i].y()));
    CHECK(img.at<unsigned char>(v, u) < 100);  // ink at the crossing
  }
  // Halfway between two crossings, diagonally: the board.
  const Eigen::Vector2d mid = 0.5 * (uv[40] + uv[50]);
  CHECK(img.at<unsigned char>(static_cast<int>(std::lround(mid.y())), static_cast<int>(std::lround(mid.x()))) > 180);
}

TEST(PatternRenderer, RefusesAPatternWithoutLines) {
  LineGridPattern p{};
  p.cols = 1;
  CHECK_THROWS(std::invalid_argument, make_line_grid_plane(p));
}

// Floor homography calibration (§3.4.2, Fig. 3.6): point-pair files and a
// rendered chessboard lying on the floor at a known pose.
#include <algorithm>
#include <cstdio>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <CppUTest/TestHarness.h>

#include "coopnav/vision/floor_calibration.hpp"
#include "coopnav/vision/floor_lines.hpp"
#include "coopnav/vision/homography.hpp"
#include "coopnav/vision/undistort_map.hpp"
#include "floor_test_scenes.hpp"

namespace {

using coopnav::vision::calibrate_floor_homography;
using coopnav::vision::ChessboardOnFloor;
using coopnav::vision::FloorPointPair;
using coopnav::vision::parse_point_pairs;

std::string error_of(const std::string& text) {
  std::istringstream in(text);
  try {
    parse_point_pairs(in, "pairs.txt");
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

// The board's floor shade: squares alternate inside the board, white margin
// of one square around it, grey floor beyond.
coopnav::sim::ShadeFn chessboard_shade(const ChessboardOnFloor& b) {
  return [b](double x, double y) {
    const double c = std::cos(b.yaw_rad), s = std::sin(b.yaw_rad);
    const double dx = x - b.origin_x_m, dy = y - b.origin_y_m;
    // Board coordinates; squares start one square before the first inner corner.
    const double bx = c * dx + s * dy + b.square_m, by = -s * dx + c * dy + b.square_m;
    const double w = (b.inner_cols + 1) * b.square_m, h = (b.inner_rows + 1) * b.square_m;
    if (bx < -b.square_m || by < -b.square_m || bx > w + b.square_m || by > h + b.square_m) {
      return cv::Vec3f(0.5f, 0.5f, 0.5f);
    }
    if (bx < 0 || by < 0 || bx > w || by > h) return cv::Vec3f(1, 1, 1);
    const int i = static_cast<int>(std::floor(bx / b.square_m)), j = static_cast<int>(std::floor(by / b.square_m));
    return (i + j) % 2 == 0 ? cv::Vec3f(0.05f, 0.05f, 0.05f) : cv::Vec3f(0.95f, 0.95f, 0.95f);
  };
}

}  // namespace

TEST_GROUP(FloorCalibration){};

TEST(FloorCalibration, PairFileWithCommentsBlankLinesAndCommasIsRead) {
  std::istringstream in("# u v x y\n\n10 20 0.3 0.1\n30,40, 0.5,-0.2  # a comment\n\t1e2 2.5e1 1 2\n");
  const auto pairs = parse_point_pairs(in, "pairs.txt");
  LONGS_EQUAL(3, pairs.size());
  DOUBLES_EQUAL(30.0, pairs[1].image_px.x(), 0.0);
  DOUBLES_EQUAL(-0.2, pairs[1].floor_m.y(), 0.0);
  DOUBLES_EQUAL(100.0, pairs[2].image_px.x(), 0.0);
}

TEST(FloorCalibration, MalformedPairLinesAreReportedWithTheirLineNumber) {
  STRCMP_CONTAINS("pairs.txt:2: 3 numbers, expected 4", error_of("1 2 3 4\n1 2 3\n").c_str());
  STRCMP_CONTAINS("pairs.txt:1: 'abc' is not a finite number", error_of("1 abc 3 4\n").c_str());
  STRCMP_CONTAINS("pairs.txt:3: more than 4 numbers", error_of("\n#\n1 2 3 4 5\n").c_str());
  STRCMP_CONTAINS("'nan' is not a finite number", error_of("1 2 nan 4\n").c_str());
}

TEST(FloorCalibration, TooFewOrCollinearPairsAreClearErrors) {
  std::vector<FloorPointPair> pairs = {{{1, 1}, {0.1, 0.0}}, {{2, 2}, {0.2, 0.0}}, {{3, 3}, {0.3, 0.1}}};
  CHECK_THROWS(std::runtime_error, calibrate_floor_homography(pairs));
  pairs = {{{1, 1}, {0.1, 0.0}}, {{2, 2}, {0.2, 0.0}}, {{3, 3}, {0.3, 0.0}}, {{4, 4}, {0.4, 0.0}}};
  try {
    calibrate_floor_homography(pairs);
    FAIL("collinear pairs accepted");
  } catch (const std::runtime_error& e) {
    STRCMP_CONTAINS("collinear", e.what());
  }
}

TEST(FloorCalibration, ChessboardOnTheFloorGivesTheCameraHomography) {
  const coopnav::CameraIntrinsics k = floor_test::floor_camera(640, 480);
  const Eigen::Isometry3d T_robot_camera = floor_test::T_robot_floor_camera();
  ChessboardOnFloor board;
  board.inner_cols = 7;
  board.inner_rows = 5;
  board.square_m = 0.03;
  board.origin_x_m = 0.28;
  board.origin_y_m = -0.09;
  board.yaw_rad = coopnav::deg_to_rad(0.0);
  coopnav::sim::Scene scene;
  coopnav::sim::ScenePlane floor;
  floor.shade = chessboard_shade(board);
  scene.planes.push_back(floor);
  coopnav::sim::RenderOptions o;
  o.supersample = 2;
  o.gray_output = true;
  o.noise_sigma_gray_levels = 1.0;
  cv::Mat gray;
  coopnav::sim::render(k, T_robot_camera, scene, o, gray);  // robot at the world origin

  Eigen::Matrix3d A_true, A_true_inv;
  CHECK(coopnav::vision::floor_homography_from_pose(k, T_robot_camera, A_true, A_true_inv) ==
        coopnav::vision::FloorHomographyStatus::kOk);
  std::vector<FloorPointPair> pairs = coopnav::vision::chessboard_point_pairs(gray, board);
  LONGS_EQUAL(35, pairs.size());
  // OpenCV may report the corners from the opposite end; the first corner's
  // image says which (the check a person does with the printed origin pixel).
  Eigen::Vector2d origin_px;
  CHECK(coopnav::vision::apply_homography(A_true, pairs.front().floor_m, origin_px));
  if ((origin_px - pairs.front().image_px).norm() > 3.0) {
    board.reverse_corner_order = true;
    pairs = coopnav::vision::chessboard_point_pairs(gray, board);
  }
  const auto cal = calibrate_floor_homography(pairs);
  std::printf("\n  chessboard calibration: rms %.3f px, max %.3f px\n", cal.rms_px, cal.max_px);
  CHECK(cal.rms_px < 0.2);
  DOUBLES_EQUAL(1.0, cal.H_image_floor(2, 2), 1e-15);
  // Same map as the analytic one over the board's corners (x 0.28..0.46 m,
  // y -0.09..0.03 m): a fraction of a pixel.
  double worst_px = 0.0;
  for (double x = 0.28; x <= 0.461; x += 0.03) {
    for (double y = -0.09; y <= 0.031; y += 0.03) {
      Eigen::Vector2d a, b;
      CHECK(coopnav::vision::apply_homography(A_true, {x, y}, a));
      CHECK(coopnav::vision::apply_homography(cal.H_image_floor, {x, y}, b));
      worst_px = std::max(worst_px, (a - b).norm());
    }
  }
  std::printf("  chessboard vs analytic homography: worst %.3f px over the board\n", worst_px);
  CHECK(worst_px < 0.5);
}

TEST(FloorCalibration, MissingChessboardIsAClearError) {
  const cv::Mat blank(120, 160, CV_8UC1, cv::Scalar(128));
  ChessboardOnFloor board;
  board.inner_cols = 7;
  board.inner_rows = 5;
  board.square_m = 0.03;
  try {
    coopnav::vision::chessboard_point_pairs(blank, board);
    FAIL("no board, no exception");
  } catch (const std::runtime_error& e) {
    STRCMP_CONTAINS("7 x 5 inner corners not found", e.what());
  }
  board.square_m = 0.0;
  CHECK_THROWS(std::runtime_error, coopnav::vision::chessboard_point_pairs(blank, board));
}

TEST(FloorCalibration, RawPixelsOfADistortedLensAreUndistortedToThePinholeHomography) {
  // Floor points seen through a webcam lens (k1 = -0.3): their raw pixels, once
  // undistorted, give the pinhole camera's analytic homography; taken as they
  // are, the DLT misses it by pixels.
  coopnav::CameraIntrinsics k = floor_test::floor_camera(640, 480);
  k.k1 = -0.30;
  k.k2 = 0.09;
  k.p1 = 0.0004;
  const coopnav::CameraIntrinsics pinhole = coopnav::vision::pinhole_part(k);
  const Eigen::Isometry3d T = floor_test::T_robot_floor_camera();
  Eigen::Matrix3d A, H_floor_image;
  CHECK(coopnav::vision::floor_homography_from_pose(pinhole, T, A, H_floor_image) ==
        coopnav::vision::FloorHomographyStatus::kOk);
  std::vector<FloorPointPair> pairs;
  for (int i = 0; i < 5; ++i) {
    for (int j = 0; j < 4; ++j) {
      const Eigen::Vector3d p_floor(0.3 + 0.1 * j, -0.15 + 0.075 * i, 0.0);
      Eigen::Vector2d raw;
      CHECK_TRUE(coopnav::project(k, T.inverse() * p_floor, raw));
      pairs.push_back({raw, p_floor.head<2>()});
    }
  }
  const auto reprojection_px = [&](const Eigen::Matrix3d& H) {
    double worst = 0.0;
    for (const FloorPointPair& p : pairs) {
      const Eigen::Vector3d a = A * Eigen::Vector3d(p.floor_m.x(), p.floor_m.y(), 1.0);
      const Eigen::Vector3d b = H * Eigen::Vector3d(p.floor_m.x(), p.floor_m.y(), 1.0);
      worst = std::max(worst, (a.head<2>() / a.z() - b.head<2>() / b.z()).norm());
    }
    return worst;
  };
  const double raw_error_px = reprojection_px(calibrate_floor_homography(pairs).H_image_floor);
  coopnav::vision::undistort_pair_pixels(pairs, k);
  const double undistorted_error_px = reprojection_px(calibrate_floor_homography(pairs).H_image_floor);
  CHECK(raw_error_px > 2.0);
  CHECK(undistorted_error_px < 1e-3);
}

#include <CppUTest/TestHarness.h>

#include <cstdio>

#include "coopnav/calibration/chessboard_detector.hpp"
#include "rendered_views.hpp"

using namespace coopnav::calibration;

TEST_GROUP(ChessboardDetector){};

TEST(ChessboardDetector, FindsInnerCornersInPatternOrderWithSubPixelAccuracy) {
  const coopnav::sim::ChessboardPattern board{};  // 9 x 6 inner corners, 25 mm
  const auto views = calib_test::renderViews(calib_test::truthCamera(), coopnav::sim::make_chessboard_plane(board),
                                             coopnav::sim::chessboard_points(board), 1, 21);
  for (const auto& view : views) {
    std::vector<Eigen::Vector2d> corners;
    CHECK(detect_chessboard(view.gray, 9, 6, corners));
    LONGS_EQUAL(54, corners.size());
    const double rms = calib_test::rmsError(corners, view.truth_px);
    std::printf("\n  chessboard: rms %.4f px, max %.4f px", rms, calib_test::maxError(corners, view.truth_px));
    CHECK(rms < 0.1);
    CHECK(calib_test::maxError(corners, view.truth_px) < 0.4);
  }
}

TEST(ChessboardDetector, FindsNothingWithoutABoard) {
  cv::Mat gray(480, 640, CV_8UC1, cv::Scalar(128));
  std::vector<Eigen::Vector2d> corners;
  CHECK_FALSE(detect_chessboard(gray, 9, 6, corners));
}

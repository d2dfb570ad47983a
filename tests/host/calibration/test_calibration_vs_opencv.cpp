// Interop: our Zhang + Levenberg-Marquardt against cv::calibrateCamera on the
// same detected points of rendered views with a known camera.
#include <CppUTest/TestHarness.h>

#include <cmath>
#include <cstdio>

#include <opencv2/calib3d.hpp>

#include "coopnav/calibration/calibrate.hpp"
#include "coopnav/calibration/chessboard_detector.hpp"
#include "coopnav/calibration/line_grid_detector.hpp"
#include "rendered_views.hpp"

using namespace coopnav::calibration;

namespace {

struct OpenCvCalibration {
  double fx, fy, cx, cy, k1, k2, p1, p2, rms;
};

// cv::calibrateCamera with the same model as ours: k1, k2, p1, p2 (k3 fixed at 0).
OpenCvCalibration opencvCalibrate(const std::vector<PlanarView>& views, cv::Size size) {
  std::vector<std::vector<cv::Point3f>> object;
  std::vector<std::vector<cv::Point2f>> image;
  for (const auto& v : views) {
    object.emplace_back();
    image.emplace_back();
    for (std::size_t i = 0; i < v.pattern_xy_m.size(); ++i) {
      object.back().emplace_back(static_cast<float>(v.pattern_xy_m[i].x()), static_cast<float>(v.pattern_xy_m[i].y()),
                                 0.0f);
      image.back().emplace_back(static_cast<float>(v.image_px[i].x()), static_cast<float>(v.image_px[i].y()));
    }
  }
  cv::Mat K, D;
  std::vector<cv::Mat> rvecs, tvecs;
  const double rms = cv::calibrateCamera(object, image, size, K, D, rvecs, tvecs, cv::CALIB_FIX_K3,
                                         cv::TermCriteria(cv::TermCriteria::COUNT + cv::TermCriteria::EPS, 100, 1e-12));
  return {K.at<double>(0, 0), K.at<double>(1, 1), K.at<double>(0, 2),
          K.at<double>(1, 2), D.at<double>(0),    D.at<double>(1),
          D.at<double>(2),    D.at<double>(3),    rms};
}

void checkAgainstOpenCvAndTruth(const std::vector<PlanarView>& views, const char* what) {
  const auto truth = calib_test::truthCamera();
  const CalibrationResult ours = calibrate_camera(views, truth.width_px, truth.height_px);
  CHECK(ours.status == CalibrationStatus::kOk);
  const OpenCvCalibration cv_ = opencvCalibrate(views, {truth.width_px, truth.height_px});
  const auto& k = ours.camera;
  std::printf(
      "\n  %s: ours   fx %.3f fy %.3f cx %.3f cy %.3f k1 %.5f k2 %.5f rms %.5f"
      "\n  %s: opencv fx %.3f fy %.3f cx %.3f cy %.3f k1 %.5f k2 %.5f rms %.5f"
      "\n  %s: truth  fx %.3f fy %.3f cx %.3f cy %.3f k1 %.5f k2 %.5f",
      what, k.fx, k.fy, k.cx, k.cy, k.k1, k.k2, ours.rms_px, what, cv_.fx, cv_.fy, cv_.cx, cv_.cy, cv_.k1, cv_.k2,
      cv_.rms, what, truth.fx, truth.fy, truth.cx, truth.cy, truth.k1, truth.k2);
  // Within 0.5 % of OpenCV's fx, fy, cx, cy and 5 % of its RMS ...
  DOUBLES_EQUAL(cv_.fx, k.fx, 0.005 * cv_.fx);
  DOUBLES_EQUAL(cv_.fy, k.fy, 0.005 * cv_.fy);
  DOUBLES_EQUAL(cv_.cx, k.cx, 0.005 * cv_.cx);
  DOUBLES_EQUAL(cv_.cy, k.cy, 0.005 * cv_.cy);
  DOUBLES_EQUAL(cv_.rms, ours.rms_px, 0.05 * cv_.rms);
  // ... and both close to the truth: 1 % in focal length and principal point.
  for (const double fx : {k.fx, cv_.fx}) DOUBLES_EQUAL(truth.fx, fx, 0.01 * truth.fx);
  for (const double fy : {k.fy, cv_.fy}) DOUBLES_EQUAL(truth.fy, fy, 0.01 * truth.fy);
  for (const double cx : {k.cx, cv_.cx}) DOUBLES_EQUAL(truth.cx, cx, 0.01 * truth.cx);
  for (const double cy : {k.cy, cv_.cy}) DOUBLES_EQUAL(truth.cy, cy, 0.01 * truth.cy);
  for (const double k1 : {k.k1, cv_.k1}) DOUBLES_EQUAL(truth.k1, k1, 0.03);
  // The detections are sub-pixel, so the fit's residual is small.
  CHECK(ours.rms_px < 0.15);
}

}  // namespace

TEST_GROUP(CalibrationVsOpenCv){};

TEST(CalibrationVsOpenCv, AgreesOnLineGridViews) {
  const auto truth = calib_test::truthCamera();
  const auto pattern = calib_test::thesisPattern();
  std::vector<PlanarView> views;
  for (const auto& r : calib_test::renderViews(truth, coopnav::sim::make_line_grid_plane(pattern),
                                               coopnav::sim::line_grid_points(pattern), 4, 31)) {
    PlanarView v;
    CHECK(detect_line_grid(r.gray, 9, 9, LineGridOptions{}, v.image_px) == LineGridStatus::kFound);
    v.pattern_xy_m = coopnav::sim::line_grid_points(pattern);
    views.push_back(std::move(v));
  }
  checkAgainstOpenCvAndTruth(views, "lines 9x9");
}

TEST(CalibrationVsOpenCv, AgreesOnChessboardViews) {
  const auto truth = calib_test::truthCamera();
  const coopnav::sim::ChessboardPattern board{};
  std::vector<PlanarView> views;
  for (const auto& r : calib_test::renderViews(truth, coopnav::sim::make_chessboard_plane(board),
                                               coopnav::sim::chessboard_points(board), 4, 41)) {
    PlanarView v;
    CHECK(detect_chessboard(r.gray, board.inner_cols, board.inner_rows, v.image_px));
    v.pattern_xy_m = coopnav::sim::chessboard_points(board);
    views.push_back(std::move(v));
  }
  checkAgainstOpenCvAndTruth(views, "chessboard 9x6");
}

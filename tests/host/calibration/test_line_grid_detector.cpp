#include <CppUTest/TestHarness.h>

#include <cstdio>

#include "coopnav/calibration/line_grid_detector.hpp"
#include "coopnav/common/angles.hpp"
#include "rendered_views.hpp"

using namespace coopnav::calibration;

namespace {

const coopnav::sim::LineGridPattern kPattern = calib_test::thesisPattern();

std::vector<calib_test::RenderedView> lineGridViews(int count, unsigned seed) {
  return calib_test::renderViews(calib_test::truthCamera(), coopnav::sim::make_line_grid_plane(kPattern),
                                 coopnav::sim::line_grid_points(kPattern), count, seed);
}

}  // namespace

TEST_GROUP(LineGridDetector){};

TEST(LineGridDetector, FindsAll81CrossingsInPatternOrderWithSubPixelAccuracy) {
  for (const auto& view : lineGridViews(2, 11)) {
    std::vector<Eigen::Vector2d> points;
    LONGS_EQUAL(static_cast<int>(LineGridStatus::kFound),
                static_cast<int>(detect_line_grid(view.gray, 9, 9, LineGridOptions{}, points)));
    LONGS_EQUAL(81, points.size());
    const double rms = calib_test::rmsError(points, view.truth_px);
    const double worst = calib_test::maxError(points, view.truth_px);
    std::printf("\n  line grid: rms %.4f px, max %.4f px", rms, worst);
    CHECK(rms < 0.08);
    // Every point is the right crossing: far closer than the ~20 px spacing.
    CHECK(worst < 0.3);
  }
}

TEST(LineGridDetector, KeepsTheOrderWhenThePatternIsRolledInItsPlane) {
  coopnav::sim::ViewPoseOptions o;
  o.count = 1;
  o.seed = 5;
  o.max_roll_deg = 0.0;
  o.fill_fraction = 0.45;  // room for the rolled board
  const auto k = calib_test::truthCamera();
  const auto plane = coopnav::sim::make_line_grid_plane(kPattern);
  Eigen::Isometry3d T = coopnav::sim::generate_view_poses(k, plane.bounds, o).front();
  // Roll the camera by 30 degrees about its optical axis: the image of the
  // pattern turns by 30 degrees, short of the 45 where the order is ambiguous.
  T = Eigen::Isometry3d(Eigen::AngleAxisd(coopnav::deg_to_rad(30.0), Eigen::Vector3d::UnitZ())) * T;
  cv::Mat gray;
  coopnav::sim::render_pattern_view(k, plane, T, calib_test::webcamLook(3), gray);
  std::vector<Eigen::Vector2d> points;
  CHECK(detect_line_grid(gray, 9, 9, LineGridOptions{}, points) == LineGridStatus::kFound);
  const auto truth = coopnav::sim::project_pattern_points(k, T, coopnav::sim::line_grid_points(kPattern));
  CHECK(calib_test::maxError(points, truth) < 0.3);
}

TEST(LineGridDetector, FindsNothingInAnImageWithoutThePattern) {
  cv::Mat gray(480, 640, CV_8UC1, cv::Scalar(120));
  gray(cv::Rect(200, 150, 240, 180)).setTo(cv::Scalar(230));  // a blank board
  std::vector<Eigen::Vector2d> points;
  CHECK(detect_line_grid(gray, 9, 9, LineGridOptions{}, points) == LineGridStatus::kLinesNotFound);
  CHECK(points.empty());
}

TEST(LineGridDetector, RefusesAPatternWithMissingLines) {
  // An 8 x 9 grid is not a 9 x 9 pattern.
  coopnav::sim::LineGridPattern eight = kPattern;
  eight.cols = 8;
  const auto views = calib_test::renderViews(calib_test::truthCamera(), coopnav::sim::make_line_grid_plane(eight),
                                             coopnav::sim::line_grid_points(eight), 1, 2);
  std::vector<Eigen::Vector2d> points;
  CHECK(detect_line_grid(views[0].gray, 9, 9, LineGridOptions{}, points) != LineGridStatus::kFound);
}

TEST(LineGridDetector, RefusesAPatternCutByTheImageBorder) {
  const auto k = calib_test::truthCamera();
  const auto plane = coopnav::sim::make_line_grid_plane(kPattern);
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = Eigen::Vector3d(0.0, -0.05, 0.3);  // crossings (0, 0) .. (8, 8) from the image centre
  cv::Mat gray;
  coopnav::sim::render_pattern_view(k, plane, T, calib_test::webcamLook(4), gray);
  std::vector<Eigen::Vector2d> points;
  CHECK(detect_line_grid(gray, 9, 9, LineGridOptions{}, points) != LineGridStatus::kFound);
}

TEST(LineGridDetector, RejectsAnImageThatIsNotEightBit) {
  cv::Mat f(480, 640, CV_32FC1, cv::Scalar(0.5));
  std::vector<Eigen::Vector2d> points;
  CHECK(detect_line_grid(f, 9, 9, LineGridOptions{}, points) == LineGridStatus::kBadImage);
}

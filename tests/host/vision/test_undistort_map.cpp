// vision::UndistortMap: the distorted frame of a webcam-like lens back to its
// pinhole part, judged by cv::remap (same maps from cv::initUndistortRectifyMap)
// and by the pinhole rendering of the same floor; no allocation per frame.
#include <CppUTest/TestHarness.h>

#include <cstdint>
#include <initializer_list>
#include <stdexcept>
#include <utility>
#include <vector>

#include <opencv2/calib3d.hpp>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "allocation_counter.hpp"
#include "coopnav/vision/undistort_map.hpp"
#include "floor_test_scenes.hpp"

using namespace coopnav;

namespace {

CameraIntrinsics webcam_lens(int w, int h, double k1 = -0.30, double k2 = 0.09) {
  CameraIntrinsics k = floor_test::floor_camera(w, h);
  k.k1 = k1;
  k.k2 = k2;
  k.p1 = 0.0004;
  k.p2 = -0.0007;
  return k;
}

cv::Mat remap_reference(const cv::Mat& src, const CameraIntrinsics& k, int fill) {
  const cv::Matx33d K(k.fx, k.skew, k.cx, 0.0, k.fy, k.cy, 0.0, 0.0, 1.0);
  const std::vector<double> D{k.k1, k.k2, k.p1, k.p2, k.k3};
  cv::Mat map1, map2, out;
  cv::initUndistortRectifyMap(K, D, cv::Mat(), K, src.size(), CV_16SC2, map1, map2);
  cv::remap(src, out, map1, map2, cv::INTER_LINEAR, cv::BORDER_CONSTANT, cv::Scalar(fill));
  return out;
}

// Mean |a - b| over the image.
double mean_abs_diff(const cv::Mat& a, const cv::Mat& b) {
  cv::Mat d;
  cv::absdiff(a, b, d);
  return cv::mean(d)[0];
}

}  // namespace

TEST_GROUP(UndistortMap){};

TEST(UndistortMap, MatchesCvRemapOnARenderedFloorAndOnNoise) {
  for (const auto& [w, h] : {std::pair{160, 120}, std::pair{640, 480}}) {
    const CameraIntrinsics k = webcam_lens(w, h);
    const cv::Mat floor =
        floor_test::render_floor_gray(k, floor_test::T_world_robot(1.5, 0.7, 30.0), floor_test::thesis_floor_lines(),
                                      floor_test::thesis_floor_appearance());
    cv::Mat noise(h, w, CV_8UC1);
    cv::randu(noise, 0, 256);
    const vision::UndistortMap map(k, 255);
    for (const cv::Mat* src : std::initializer_list<const cv::Mat*>{&floor, &noise}) {
      cv::Mat ours(h, w, CV_8UC1, cv::Scalar(7));
      CHECK_TRUE(map.apply(*src, ours));
      const cv::Mat ref = remap_reference(*src, k, 255);
      cv::Mat d;
      cv::absdiff(ours, ref, d);
      double max_d = 0.0;
      cv::minMaxLoc(d, nullptr, &max_d);
      CHECK_TEXT(max_d <= 1.0, "more than one gray level from cv::remap");
      CHECK(cv::countNonZero(d) <= w * h / 20);  // rounding of the weights only
    }
  }
}

TEST(UndistortMap, TheUndistortedLensFrameIsThePinholeFrame) {
  // The same floor, rendered once through the lens and once through its
  // pinhole part: undistorting the first gives (nearly) the second, and far
  // closer than the distorted frame itself is.
  const CameraIntrinsics k = webcam_lens(320, 240);
  const CameraIntrinsics pinhole = vision::pinhole_part(k);
  CHECK_TRUE(vision::has_lens_distortion(k));
  CHECK_FALSE(vision::has_lens_distortion(pinhole));
  const Eigen::Isometry3d T = floor_test::T_world_robot(1.5, 0.7, 30.0);
  const auto lines = floor_test::thesis_floor_lines();
  const auto look = floor_test::thesis_floor_appearance();
  const cv::Mat distorted = floor_test::render_floor_gray(k, T, lines, look, 0.0);
  const cv::Mat truth = floor_test::render_floor_gray(pinhole, T, lines, look, 0.0);
  const vision::UndistortMap map(k, 255);
  cv::Mat undistorted(240, 320, CV_8UC1);
  CHECK_TRUE(map.apply(distorted, undistorted));
  const double before = mean_abs_diff(distorted, truth), after = mean_abs_diff(undistorted, truth);
  CHECK_TEXT(before > 3.0 * after, "undistortion did not bring the frame to the pinhole one");
  CHECK(after < 1.5);  // gray levels: interpolation at joint edges only
}

TEST(UndistortMap, OutsideTheFrameIsTheFillValueAndRowsAreLimited) {
  // Pincushion (k1 > 0): the corners of the pinhole frame lie outside the lens frame.
  const CameraIntrinsics k = webcam_lens(160, 120, 0.4, 0.0);
  const vision::UndistortMap map(k, 200);
  const cv::Mat src(120, 160, CV_8UC1, cv::Scalar(10));
  cv::Mat out(120, 160, CV_8UC1, cv::Scalar(0));
  CHECK_TRUE(map.apply(src, out, 0, 60));
  LONGS_EQUAL(200, out.at<std::uint8_t>(0, 0));   // corner: outside
  LONGS_EQUAL(10, out.at<std::uint8_t>(59, 80));  // centre: inside
  LONGS_EQUAL(0, out.at<std::uint8_t>(60, 80));   // row 60 not asked for
  LONGS_EQUAL(0, out.at<std::uint8_t>(119, 0));
  CHECK_TRUE(map.apply(src, out, 60));
  LONGS_EQUAL(200, out.at<std::uint8_t>(119, 0));
  // Wrong size, type or in place: refused, nothing written.
  cv::Mat small(60, 80, CV_8UC1, cv::Scalar(3));
  CHECK_FALSE(map.apply(src, small));
  LONGS_EQUAL(3, small.at<std::uint8_t>(0, 0));
  cv::Mat in_place = src.clone();
  CHECK_FALSE(map.apply(in_place, in_place));
  cv::Mat color(120, 160, CV_8UC3);
  CHECK_FALSE(map.apply(color, out));
}

TEST(UndistortMap, ApplyDoesNotAllocate) {
  const CameraIntrinsics k = webcam_lens(640, 480);
  const vision::UndistortMap map(k, 255);
  cv::Mat src(480, 640, CV_8UC1), out(480, 640, CV_8UC1);
  cv::randu(src, 0, 256);
  coopnav::test::CountAllocations count;
  for (int i = 0; i < 3; ++i) CHECK_TRUE(map.apply(src, out));
  LONGS_EQUAL(0, count.stop().total());
}

TEST(UndistortMap, RefusesADegenerateCamera) {
  CameraIntrinsics k = webcam_lens(160, 120);
  k.fx = 0.0;
  CHECK_THROWS(std::invalid_argument, vision::UndistortMap(k, 255));
  k = webcam_lens(0, 120);
  CHECK_THROWS(std::invalid_argument, vision::UndistortMap(k, 255));
}

TEST(UndistortMap, DecimationByTwoIsTheBlockMeanAndItsCameraIsTheDecimatedPinhole) {
  // No distortion: the 2x map of a frame is cv::resize(INTER_AREA) by 1/2.
  CameraIntrinsics pinhole = floor_test::floor_camera(640, 480);
  cv::Mat src(480, 640, CV_8UC1);
  cv::randu(src, 0, 256);
  const vision::UndistortMap half(pinhole, 255, 2);
  LONGS_EQUAL(320, half.width_px());
  LONGS_EQUAL(240, half.height_px());
  cv::Mat ours(240, 320, CV_8UC1), ref;
  CHECK_TRUE(half.apply(src, ours));
  cv::resize(src, ref, cv::Size(320, 240), 0, 0, cv::INTER_AREA);
  cv::Mat d;
  cv::absdiff(ours, ref, d);
  double max_d = 0.0;
  cv::minMaxLoc(d, nullptr, &max_d);
  CHECK(max_d <= 1.0);
  // With a lens: the decimated undistorted frame is the decimated pinhole camera's rendering.
  const CameraIntrinsics k = webcam_lens(640, 480);
  const CameraIntrinsics small = vision::decimated_pinhole(k, 2);
  LONGS_EQUAL(320, small.width_px);
  DOUBLES_EQUAL(k.fx / 2, small.fx, 1e-12);
  DOUBLES_EQUAL((k.cx - 0.5) / 2, small.cx, 1e-12);
  const Eigen::Vector3d full = vision::decimation_matrix(2) * Eigen::Vector3d(small.cx, small.cy, 1.0);
  DOUBLES_EQUAL(k.cx, full.x(), 1e-12);  // the principal points agree
  const Eigen::Isometry3d T = floor_test::T_world_robot(1.5, 0.7, 30.0);
  const auto lines = floor_test::thesis_floor_lines();
  const auto look = floor_test::thesis_floor_appearance();
  const cv::Mat distorted = floor_test::render_floor_gray(k, T, lines, look, 0.0);
  const cv::Mat truth = floor_test::render_floor_gray(small, T, lines, look, 0.0);
  const vision::UndistortMap map(k, 255, 2);
  cv::Mat undistorted(240, 320, CV_8UC1);
  CHECK_TRUE(map.apply(distorted, undistorted));
  CHECK(mean_abs_diff(undistorted, truth) < 2.0);
  CHECK_THROWS(std::invalid_argument, vision::UndistortMap(k, 255, 0));
  CHECK_THROWS(std::invalid_argument, vision::UndistortMap(k, 255, 9));
}

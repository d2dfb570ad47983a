// Threshold (thesis §3.4.1): fixed and Otsu, against cv::threshold.
#include <random>

#include <CppUTest/TestHarness.h>
#include <opencv2/imgproc.hpp>

#include "coopnav/vision/threshold.hpp"
#include "floor_test_scenes.hpp"

namespace {

using coopnav::vision::binarize;
using coopnav::vision::otsu_threshold;
using coopnav::vision::Polarity;
using coopnav::vision::ThresholdConfig;
using coopnav::vision::ThresholdStatus;

cv::Mat rendered_floor() {
  return floor_test::render_floor_gray(floor_test::floor_camera(160, 120), floor_test::T_world_robot(1.5, 0.7, 30.0),
                                       floor_test::thesis_floor_lines(), floor_test::thesis_floor_appearance(), 3.0);
}

cv::Mat bimodal_random(unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> dark(60.0, 12.0), bright(190.0, 20.0);
  std::bernoulli_distribution is_dark(0.3);
  cv::Mat img(90, 70, CV_8UC1);
  for (int y = 0; y < img.rows; ++y) {
    for (int x = 0; x < img.cols; ++x) {
      img.at<std::uint8_t>(y, x) = cv::saturate_cast<std::uint8_t>(is_dark(rng) ? dark(rng) : bright(rng));
    }
  }
  return img;
}

}  // namespace

TEST_GROUP(FloorThreshold){};

TEST(FloorThreshold, FixedDarkIsSetMatchesOpenCvBinaryInv) {
  const cv::Mat gray = rendered_floor();
  cv::Mat ours(gray.size(), CV_8UC1), theirs;
  ThresholdConfig c;
  c.threshold = 120;
  c.polarity = Polarity::kDarkIsSet;
  int used = -1;
  CHECK(binarize(gray, c, ours, &used) == ThresholdStatus::kOk);
  LONGS_EQUAL(120, used);
  cv::threshold(gray, theirs, 120, 255, cv::THRESH_BINARY_INV);
  LONGS_EQUAL(0, cv::countNonZero(ours != theirs));
  CHECK(cv::countNonZero(ours) > 0);  // the joints are there
}

TEST(FloorThreshold, FixedBrightIsSetMatchesOpenCvBinary) {
  const cv::Mat gray = rendered_floor();
  cv::Mat ours(gray.size(), CV_8UC1), theirs;
  ThresholdConfig c;
  c.threshold = 100;
  c.polarity = Polarity::kBrightIsSet;
  CHECK(binarize(gray, c, ours) == ThresholdStatus::kOk);
  cv::threshold(gray, theirs, 100, 255, cv::THRESH_BINARY);
  LONGS_EQUAL(0, cv::countNonZero(ours != theirs));
}

TEST(FloorThreshold, OtsuPicksTheSameThresholdAsOpenCv) {
  for (unsigned seed = 1; seed <= 5; ++seed) {
    const cv::Mat gray = bimodal_random(seed);
    cv::Mat dummy;
    const double theirs = cv::threshold(gray, dummy, 0, 255, cv::THRESH_BINARY | cv::THRESH_OTSU);
    LONGS_EQUAL(static_cast<long>(theirs), otsu_threshold(gray));
  }
  const cv::Mat floor = rendered_floor();
  cv::Mat dummy;
  const double theirs = cv::threshold(floor, dummy, 0, 255, cv::THRESH_BINARY | cv::THRESH_OTSU);
  LONGS_EQUAL(static_cast<long>(theirs), otsu_threshold(floor));
}

TEST(FloorThreshold, OtsuConfigSeparatesJointsFromTiles) {
  const cv::Mat gray = rendered_floor();
  cv::Mat ours(gray.size(), CV_8UC1);
  ThresholdConfig c;
  c.use_otsu = true;
  int used = -1;
  CHECK(binarize(gray, c, ours, &used) == ThresholdStatus::kOk);
  // Tiles render at ~198 and joints at ~52 gray levels: Otsu falls between.
  CHECK(used > 60 && used < 190);
  LONGS_EQUAL(otsu_threshold(gray), used);
}

TEST(FloorThreshold, UniformImageOtsuIsZero) {
  const cv::Mat flat(40, 30, CV_8UC1, cv::Scalar(77));
  LONGS_EQUAL(0, otsu_threshold(flat));
}

TEST(FloorThreshold, WrongBinaryBufferIsRejectedNotReallocated) {
  const cv::Mat gray(40, 30, CV_8UC1, cv::Scalar(77));
  cv::Mat wrong_size(41, 30, CV_8UC1), wrong_type(40, 30, CV_16UC1);
  const ThresholdConfig c;
  CHECK(binarize(gray, c, wrong_size) == ThresholdStatus::kWrongImage);
  LONGS_EQUAL(41, wrong_size.rows);
  CHECK(binarize(gray, c, wrong_type) == ThresholdStatus::kWrongImage);
  cv::Mat color(40, 30, CV_8UC3), binary(40, 30, CV_8UC1);
  CHECK(binarize(color, c, binary) == ThresholdStatus::kWrongImage);
}

TEST(FloorThreshold, ThresholdOutsideByteRangeIsRejected) {
  const cv::Mat gray(40, 30, CV_8UC1, cv::Scalar(77));
  cv::Mat binary(40, 30, CV_8UC1);
  ThresholdConfig c;
  c.threshold = 256;
  CHECK(binarize(gray, c, binary) == ThresholdStatus::kBadThreshold);
  c.threshold = -1;
  CHECK(binarize(gray, c, binary) == ThresholdStatus::kBadThreshold);
}

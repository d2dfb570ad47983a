// Threshold (thesis §3.4.1): fixed and Otsu against cv::threshold; the local
// mean against cv::adaptiveThreshold, and under uneven light.
#include <cstdio>
#include <random>
#include <stdexcept>
#include <string>

#include <CppUTest/TestHarness.h>
#include <opencv2/imgproc.hpp>

#include "allocation_counter.hpp"
#include "coopnav/vision/local_threshold.hpp"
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

// ---- The local-mean threshold (local_threshold.hpp) ------------------------

namespace {

using coopnav::vision::LocalMeanThreshold;

// The rendered floor under a light falling off across the image: from 100 %
// at the left edge to `dim` at the right, and a further `half` on the lower
// half (a shadow). Tiles ~198, joints ~52 gray levels unlit.
cv::Mat unevenly_lit(const cv::Mat& gray, double dim, double half) {
  cv::Mat out(gray.size(), CV_8UC1);
  for (int y = 0; y < gray.rows; ++y) {
    for (int x = 0; x < gray.cols; ++x) {
      const double light = (1.0 - (1.0 - dim) * x / (gray.cols - 1.0)) * (y >= gray.rows / 2 ? half : 1.0);
      out.at<std::uint8_t>(y, x) = cv::saturate_cast<std::uint8_t>(gray.at<std::uint8_t>(y, x) * light);
    }
  }
  return out;
}

}  // namespace

TEST(FloorThreshold, LocalMeanMatchesOpenCvsBoxSumsPixelForPixel) {
  const cv::Mat scenes[] = {bimodal_random(7), rendered_floor(), unevenly_lit(rendered_floor(), 0.3, 0.6)};
  long compared = 0;
  for (const cv::Mat& gray : scenes) {
    for (const int block : {3, 5, 15, 31, 51}) {
      // OpenCV's window sums (edges repeated), and the test in integers.
      cv::Mat sums;
      cv::boxFilter(gray, sums, CV_32S, cv::Size(block, block), cv::Point(-1, -1), false, cv::BORDER_REPLICATE);
      for (const int percent : {40, 60, 85, 100}) {
        for (const Polarity p : {Polarity::kDarkIsSet, Polarity::kBrightIsSet}) {
          LocalMeanThreshold t(gray.cols, gray.rows, block, percent, p);
          cv::Mat ours(gray.size(), CV_8UC1);
          CHECK(t.apply(gray, ours) == ThresholdStatus::kOk);
          int differ = 0;
          for (int y = 0; y < gray.rows; ++y) {
            for (int x = 0; x < gray.cols; ++x) {
              const long lhs = 100L * block * block * gray.at<std::uint8_t>(y, x);
              const long rhs = static_cast<long>(percent) * sums.at<std::int32_t>(y, x);
              const bool set = p == Polarity::kDarkIsSet ? lhs <= rhs : lhs > rhs;
              if ((ours.at<std::uint8_t>(y, x) == 255) != set) ++differ;
            }
          }
          CHECK_TEXT(differ == 0, ("block " + std::to_string(block) + " percent " + std::to_string(percent) + ": " +
                                   std::to_string(differ) + " pixels differ")
                                      .c_str());
          compared += static_cast<long>(gray.total());
        }
      }
    }
  }
  CHECK(compared > 0);
}

// Uneven light (30 % at the right edge, a shadow of 60 % on the lower half):
// the threshold tuned for even light marks the dim tiles as joints, Otsu's
// splits the light instead of the joints, the local mean minus an offset
// marks the shadow's edge; a percentage of the local mean keeps the joints.
TEST(FloorThreshold, LocalMeanKeepsTheJointsUnderUnevenLightWhereGlobalThresholdsFail) {
  const cv::Mat even = rendered_floor();
  cv::Mat truth(even.size(), CV_8UC1);
  ThresholdConfig fixed;
  fixed.threshold = 120;
  CHECK(binarize(even, fixed, truth) == ThresholdStatus::kOk);
  const double joints = cv::countNonZero(truth);
  CHECK(joints > 0.02 * static_cast<double>(even.total()));

  const cv::Mat lit = unevenly_lit(even, 0.3, 0.6);
  const auto wrong = [&](const cv::Mat& binary) { return cv::countNonZero(binary != truth) / joints; };
  cv::Mat global(lit.size(), CV_8UC1), otsu(lit.size(), CV_8UC1), local(lit.size(), CV_8UC1);
  CHECK(binarize(lit, fixed, global) == ThresholdStatus::kOk);
  ThresholdConfig by_otsu;
  by_otsu.use_otsu = true;
  CHECK(binarize(lit, by_otsu, otsu) == ThresholdStatus::kOk);
  LocalMeanThreshold t(lit.cols, lit.rows, 31, 60, Polarity::kDarkIsSet);
  CHECK(t.apply(lit, local) == ThresholdStatus::kOk);
  const double w_global = wrong(global), w_otsu = wrong(otsu), w_local = wrong(local);
  {
    cv::Mat diff_local(lit.size(), CV_8UC1);
    cv::adaptiveThreshold(lit, diff_local, 255, cv::ADAPTIVE_THRESH_MEAN_C, cv::THRESH_BINARY_INV, 31, 15);
    std::printf("  cv::adaptiveThreshold (mean - 15): %.2f\n", wrong(diff_local));
  }
  std::printf("\n  wrong pixels per joint pixel: fixed %.2f, Otsu %.2f, local mean %.2f\n", w_global, w_otsu, w_local);
  CHECK(w_global > 1.0);
  CHECK(w_otsu > 0.5);
  CHECK(w_local < 0.25);
}

TEST(FloorThreshold, LocalMeanRefusesBadBlocksAndWrongImagesWithoutAllocating) {
  CHECK_THROWS(std::invalid_argument, LocalMeanThreshold(160, 120, 4, 0, Polarity::kDarkIsSet));
  CHECK_THROWS(std::invalid_argument, LocalMeanThreshold(160, 120, 1, 0, Polarity::kDarkIsSet));
  CHECK_THROWS(std::invalid_argument, LocalMeanThreshold(160, 120, 257, 0, Polarity::kDarkIsSet));
  CHECK_THROWS(std::invalid_argument, LocalMeanThreshold(160, 120, 31, 101, Polarity::kDarkIsSet));
  CHECK_THROWS(std::invalid_argument, LocalMeanThreshold(160, 120, 31, 0, Polarity::kDarkIsSet));
  CHECK_THROWS(std::invalid_argument, LocalMeanThreshold(0, 120, 31, 0, Polarity::kDarkIsSet));
  LocalMeanThreshold t(160, 120, 31, 60, Polarity::kDarkIsSet);
  const cv::Mat gray = rendered_floor();
  cv::Mat wrong_size(121, 160, CV_8UC1), binary(120, 160, CV_8UC1);
  CHECK(t.apply(gray, wrong_size) == ThresholdStatus::kWrongImage);
  LONGS_EQUAL(121, wrong_size.rows);
  const cv::Mat small(60, 80, CV_8UC1, cv::Scalar(9));
  CHECK(t.apply(small, binary) == ThresholdStatus::kWrongImage);
  bool all_ok = true;
  coopnav::test::CountAllocations counter;
  for (int i = 0; i < 10; ++i) all_ok = all_ok && t.apply(gray, binary) == ThresholdStatus::kOk;
  const auto counted = counter.stop();
  CHECK(all_ok);
  LONGS_EQUAL(0, counted.total());
}

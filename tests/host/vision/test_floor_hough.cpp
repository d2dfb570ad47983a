// Hough transform (Eq. 2.9 / 3.18): behaviour and agreement with cv::HoughLines.
#include <cstdio>
#include <cstdlib>
#include <new>
#include <random>
#include <stdexcept>

#include <CppUTest/TestHarness.h>
#include <opencv2/imgproc.hpp>

#include "allocation_counter.hpp"
#include "coopnav/vision/hough.hpp"
#include "coopnav/vision/image_line.hpp"
#include "coopnav/vision/threshold.hpp"
#include "floor_test_scenes.hpp"

namespace {

using coopnav::vision::HoughConfig;
using coopnav::vision::HoughDetector;
using coopnav::vision::HoughLines;
using coopnav::vision::HoughStatus;
using coopnav::vision::kMaxLinesPerFrame;

HoughConfig config_for(int w, int h, int vote_threshold) {
  HoughConfig c;
  c.width_px = w;
  c.height_px = h;
  c.vote_threshold = vote_threshold;
  return c;
}

// Floor image -> binary (dark joints set), as the floor pipeline does.
cv::Mat floor_binary(int w, int h, double x_m, double y_m, double yaw_deg, unsigned seed = 1) {
  const cv::Mat gray =
      floor_test::render_floor_gray(floor_test::floor_camera(w, h), floor_test::T_world_robot(x_m, y_m, yaw_deg),
                                    floor_test::thesis_floor_lines(), floor_test::thesis_floor_appearance(), 2.0, seed);
  cv::Mat binary(gray.size(), CV_8UC1);
  coopnav::vision::ThresholdConfig t;
  t.threshold = 120;
  CHECK(coopnav::vision::binarize(gray, t, binary) == coopnav::vision::ThresholdStatus::kOk);
  return binary;
}

struct Bin {
  double rho_px, theta_rad;
  int votes;
};

// True when two (rho, theta) lines are within one bin of each other in both
// parameters, treating (rho, theta) and (-rho, theta - pi) as the same line.
bool within_one_bin(const Bin& a, const Bin& b, double rho_res, double theta_res) {
  const double tol_rho = rho_res * 1.01, tol_theta = theta_res * 1.01;
  const double dt = a.theta_rad - b.theta_rad;
  if (std::abs(dt) <= tol_theta && std::abs(a.rho_px - b.rho_px) <= tol_rho) return true;
  if (std::abs(std::abs(dt) - coopnav::kPi) <= tol_theta && std::abs(a.rho_px + b.rho_px) <= tol_rho) return true;
  return false;
}

std::vector<Bin> opencv_lines(const cv::Mat& binary, const HoughConfig& c) {
  std::vector<cv::Vec3f> lines;
  cv::HoughLines(binary, lines, c.rho_resolution_px, coopnav::kPi / c.theta_bins, c.vote_threshold);
  std::vector<Bin> out;
  for (const cv::Vec3f& l : lines) out.push_back({l[0], l[1], static_cast<int>(l[2])});
  return out;
}

std::vector<Bin> our_bins(const HoughLines& lines) {
  std::vector<Bin> out;
  for (std::size_t i = 0; i < lines.lines.size(); ++i) {
    out.push_back({lines.lines[i].bin_rho_px, lines.lines[i].bin_theta_rad, lines.lines[i].votes});
  }
  return out;
}

// OpenCV's 4-neighbour maxima include near-duplicates of one thick line: the
// "butterfly" of its peak, a few rho bins further at each next theta bin, all
// inside the same band of set pixels. Its strong, distinct lines: votes >=
// 2 x threshold, and not a line whose visible segment lies within the joint's
// width of a stronger OpenCV line (3 % of the image width: 4.8 px at 160 x 120,
// where the rendered 12 mm joints are 3 to 5 px wide).
bool same_image_band(const Bin& a, const Bin& b, int w, int h) {
  Eigen::Vector2d p0, p1;
  if (!coopnav::vision::clip_line_to_image(a.rho_px, a.theta_rad, w, h, p0, p1)) return false;
  const double band_px = 0.03 * w;
  auto distance = [&](const Eigen::Vector2d& p) {
    return std::abs(p.x() * std::cos(b.theta_rad) + p.y() * std::sin(b.theta_rad) - b.rho_px);
  };
  return distance(p0) <= band_px && distance(p1) <= band_px;
}

std::vector<Bin> strong_distinct(const std::vector<Bin>& lines, const HoughConfig& c) {
  std::vector<Bin> kept;
  for (const Bin& l : lines) {  // cv::HoughLines sorts strongest first
    if (l.votes < 2 * c.vote_threshold) continue;
    bool duplicate = false;
    for (const Bin& k : kept) duplicate = duplicate || same_image_band(l, k, c.width_px, c.height_px);
    if (!duplicate) kept.push_back(l);
  }
  return kept;
}

bool has_line_within_one_bin(const std::vector<Bin>& set, const Bin& l, const HoughConfig& c) {
  for (const Bin& s : set) {
    if (within_one_bin(s, l, c.rho_resolution_px, coopnav::kPi / c.theta_bins)) return true;
  }
  return false;
}

void check_agrees_with_opencv(int w, int h, double x_m, double y_m, double yaw_deg, std::size_t& compared) {
  const HoughConfig c = config_for(w, h, w / 4);
  HoughDetector detector(c);
  const cv::Mat binary = floor_binary(w, h, x_m, y_m, yaw_deg);
  HoughLines lines;
  CHECK(detector.detect(binary, lines) == HoughStatus::kOk);
  const std::vector<Bin> ours = our_bins(lines);
  const std::vector<Bin> theirs = opencv_lines(binary, c);
  for (const Bin& l : ours) CHECK_TEXT(has_line_within_one_bin(theirs, l, c), "our line not in OpenCV's");
  for (const Bin& l : strong_distinct(theirs, c)) {
    if (!has_line_within_one_bin(ours, l, c)) {
      std::printf("\nmismatch at pose %.1f %.1f %.0f %dx%d missing cv %.1f %.1f %d\n", x_m, y_m, yaw_deg, w, h,
                  l.rho_px, coopnav::rad_to_deg(l.theta_rad), l.votes);
      for (const Bin& b : ours)
        std::printf("  ours %.1f %.1f %d\n", b.rho_px, coopnav::rad_to_deg(b.theta_rad), b.votes);
      for (const Bin& b : theirs)
        std::printf("  cv %.1f %.1f %d\n", b.rho_px, coopnav::rad_to_deg(b.theta_rad), b.votes);
    }
    CHECK_TEXT(has_line_within_one_bin(ours, l, c), "strong OpenCV line missing from ours");
    ++compared;
  }
}

// A binary image with one 1-px line drawn by OpenCV.
cv::Mat binary_with_line(int w, int h, cv::Point a, cv::Point b) {
  cv::Mat img(h, w, CV_8UC1, cv::Scalar(0));
  cv::line(img, a, b, cv::Scalar(255), 1, cv::LINE_8);
  return img;
}

}  // namespace

TEST_GROUP(FloorHough){};

TEST(FloorHough, VerticalLineIsFoundAtItsColumnWithOneVotePerPixel) {
  const HoughConfig c = config_for(160, 120, 40);
  HoughDetector detector(c);
  HoughLines lines;
  CHECK(detector.detect(binary_with_line(160, 120, {37, 0}, {37, 119}), lines) == HoughStatus::kOk);
  LONGS_EQUAL(1, lines.lines.size());
  LONGS_EQUAL(120, lines.lines[0].votes);
  DOUBLES_EQUAL(37.0, lines.lines[0].bin_rho_px, 1e-6);
  DOUBLES_EQUAL(0.0, lines.lines[0].bin_theta_rad, 1e-6);
  DOUBLES_EQUAL(37.0, lines.lines[0].rho_px, 0.05);
  DOUBLES_EQUAL(0.0, lines.lines[0].theta_rad, coopnav::deg_to_rad(0.1));
}

TEST(FloorHough, AllBlackFrameYieldsNoLines) {
  HoughDetector detector(config_for(160, 120, 40));
  HoughLines lines;
  CHECK(detector.detect(cv::Mat(120, 160, CV_8UC1, cv::Scalar(0)), lines) == HoughStatus::kOk);
  LONGS_EQUAL(0, lines.lines.size());
}

TEST(FloorHough, AllWhiteFrameYieldsNoLines) {
  HoughDetector detector(config_for(160, 120, 40));
  HoughLines lines;
  CHECK(detector.detect(cv::Mat(120, 160, CV_8UC1, cv::Scalar(255)), lines) == HoughStatus::kTooManySetPixels);
  LONGS_EQUAL(0, lines.lines.size());
}

TEST(FloorHough, NoiseFramesYieldNoLines) {
  HoughDetector detector(config_for(160, 120, 40));
  for (const double density : {0.05, 0.2, 0.45}) {
    std::mt19937 rng(11);
    std::bernoulli_distribution set(density);
    cv::Mat noise(120, 160, CV_8UC1);
    for (int y = 0; y < noise.rows; ++y) {
      for (int x = 0; x < noise.cols; ++x) noise.at<std::uint8_t>(y, x) = set(rng) ? 255 : 0;
    }
    HoughLines lines;
    CHECK(detector.detect(noise, lines) == HoughStatus::kOk);
    LONGS_EQUAL(0, lines.lines.size());
    // The frame did vote: OpenCV's transform finds many "lines" in it.
    if (density > 0.1) {
      std::vector<cv::Vec2f> cv_lines;
      cv::HoughLines(noise, cv_lines, 1.0, coopnav::kPi / 180, 40);
      CHECK(cv_lines.size() > 10);
    }
  }
}

TEST(FloorHough, SameLinesAsOpenCvOnRenderedFloorImages) {
  std::size_t compared = 0;
  const double poses[][3] = {{1.5, 0.7, 30.0}, {2.0, 1.7, 80.0},  {3.0, 2.6, -110.0},
                             {1.0, 1.2, 10.0}, {2.5, 2.1, 200.0}, {3.1, 2.8, -95.0}};
  for (const auto& p : poses) check_agrees_with_opencv(160, 120, p[0], p[1], p[2], compared);
  check_agrees_with_opencv(320, 240, 2.0, 1.7, 80.0, compared);
  CHECK(compared >= 8);  // the comparison really covered lines
}

TEST(FloorHough, KeepsTheStrongestKMaxLinesPerFrameAndCountsTheRest) {
  // 40 horizontal lines of lengths 41..80 px, spaced 6 px apart.
  cv::Mat img(260, 100, CV_8UC1, cv::Scalar(0));
  for (int i = 0; i < 40; ++i) img.row(10 + 6 * i).colRange(0, 41 + i).setTo(255);
  HoughConfig c = config_for(100, 260, 30);
  c.nms_rho_bins = 2;
  c.contrast_offset_rho_bins = 3;
  HoughDetector detector(c);
  HoughLines lines;
  CHECK(detector.detect(img, lines) == HoughStatus::kOk);
  LONGS_EQUAL(kMaxLinesPerFrame, lines.lines.size());
  LONGS_EQUAL(40 - kMaxLinesPerFrame, lines.dropped);
  LONGS_EQUAL(80, lines.lines[0].votes);  // strongest first
  for (std::size_t i = 1; i < lines.lines.size(); ++i) CHECK(lines.lines[i - 1].votes >= lines.lines[i].votes);
  CHECK(lines.lines[lines.lines.size() - 1].votes > 80 - static_cast<int>(kMaxLinesPerFrame) - 1);
}

TEST(FloorHough, RefinementLocatesAThickLineBetterThanItsBin) {
  // A 5-px wide band whose centre line is x cos t + y sin t = rho, t and rho between bins.
  const int w = 160, h = 120;
  const double theta = coopnav::deg_to_rad(20.4), rho = 70.3;
  cv::Mat img(h, w, CV_8UC1, cv::Scalar(0));
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      if (std::abs(x * std::cos(theta) + y * std::sin(theta) - rho) <= 2.5) img.at<std::uint8_t>(y, x) = 255;
    }
  }
  HoughDetector detector(config_for(w, h, 40));
  HoughLines lines;
  CHECK(detector.detect(img, lines) == HoughStatus::kOk);
  LONGS_EQUAL(1, lines.lines.size());
  const auto& l = lines.lines[0];
  DOUBLES_EQUAL(rho, l.rho_px, 0.3);
  DOUBLES_EQUAL(theta, l.theta_rad, coopnav::deg_to_rad(0.3));
  CHECK(std::abs(l.rho_px - rho) < std::abs(l.bin_rho_px - rho));
}

TEST(FloorHough, DetectDoesNotAllocate) {
  HoughDetector detector(config_for(320, 240, 80));
  const cv::Mat binary = floor_binary(320, 240, 2.0, 1.7, 80.0);
  HoughLines lines;
  coopnav::test::CountAllocations counter;
  for (int i = 0; i < 3; ++i) CHECK(detector.detect(binary, lines) == HoughStatus::kOk);
  LONGS_EQUAL(0, counter.stop().allocations);
  CHECK(lines.lines.size() > 0);
}

TEST(FloorHough, AllocationCounterSeesAnAllocation) {
  coopnav::test::CountAllocations counter;
  cv::Mat m(10, 10, CV_8UC1);  // OpenCV allocates the pixels
  CHECK(counter.stop().allocations > 0);
}

TEST(FloorHough, WrongImageIsRejected) {
  HoughDetector detector(config_for(160, 120, 40));
  HoughLines lines;
  for (int i = 0; i < 3; ++i) lines.lines.push_back(coopnav::vision::HoughLine{});
  CHECK(detector.detect(cv::Mat(120, 161, CV_8UC1, cv::Scalar(0)), lines) == HoughStatus::kWrongImage);
  LONGS_EQUAL(0, lines.lines.size());
  CHECK(detector.detect(cv::Mat(120, 160, CV_8UC3, cv::Scalar(0)), lines) == HoughStatus::kWrongImage);
}

TEST(FloorHough, BadConfigurationThrowsAtStartUp) {
  CHECK_THROWS(std::invalid_argument, HoughDetector(config_for(0, 120, 40)));
  CHECK_THROWS(std::invalid_argument, HoughDetector(config_for(160, 120, 0)));
  HoughConfig c = config_for(160, 120, 40);
  c.theta_bins = 2;
  CHECK_THROWS(std::invalid_argument, HoughDetector{c});
  c = config_for(4000, 4000, 40);
  c.rho_resolution_px = 20.0;  // a cell could overflow 16 bits
  CHECK_THROWS(std::invalid_argument, HoughDetector{c});
}

TEST(FloorHough, OddThetaBinCountVotesTheLastRowToo) {
  // 179 bins: the last row (theta = 178 pi / 179) is voted on its own. A line
  // at that angle: x cos t + y sin t = rho, drawn 1 px wide.
  const int w = 160, h = 120;
  HoughConfig c = config_for(w, h, 40);
  c.theta_bins = 179;
  const double theta = 178.0 * coopnav::kPi / 179.0, rho = -60.0;
  cv::Mat img(h, w, CV_8UC1, cv::Scalar(0));
  for (int y = 0; y < h; ++y) {
    const double x = (rho - y * std::sin(theta)) / std::cos(theta);
    const int xi = static_cast<int>(std::lround(x));
    if (xi >= 0 && xi < w) img.at<std::uint8_t>(y, xi) = 255;
  }
  HoughDetector detector(c);
  HoughLines lines;
  CHECK(detector.detect(img, lines) == HoughStatus::kOk);
  CHECK(lines.lines.size() >= 1);
  std::vector<cv::Vec3f> cv_lines;
  cv::HoughLines(img, cv_lines, 1.0, coopnav::kPi / 179, 40);
  CHECK(!cv_lines.empty());
  LONGS_EQUAL(static_cast<long>(cv_lines[0][2]), lines.lines[0].votes);
  CHECK(within_one_bin({lines.lines[0].bin_rho_px, lines.lines[0].bin_theta_rad, 0},
                       {cv_lines[0][0], cv_lines[0][1], 0}, 1.0, coopnav::kPi / 179));
  DOUBLES_EQUAL(theta, lines.lines[0].theta_rad, coopnav::kPi / 179);
}

// coopnav/vision/threshold.hpp — grayscale to binary (thesis §3.4.1: a fixed
// threshold determined off-line, here from configuration; optionally Otsu's).
//
// The binary image is the caller's, allocated once at start-up; these calls
// never allocate, never throw and are real-time safe. O(w h).
#pragma once

#include <cstdint>

#include <opencv2/core.hpp>

namespace coopnav::vision {

// Which side of the threshold becomes a set (255) pixel. Floor joints are
// darker than the tiles in the thesis's images: kDarkIsSet.
enum class Polarity {
  kDarkIsSet,    // set iff gray <= threshold (cv::THRESH_BINARY_INV)
  kBrightIsSet,  // set iff gray > threshold (cv::THRESH_BINARY)
};

struct ThresholdConfig {
  int threshold = 128;  // 0..255, used unless use_otsu
  bool use_otsu = false;
  Polarity polarity = Polarity::kDarkIsSet;
};

enum class ThresholdStatus {
  kOk,
  kWrongImage,    // gray not CV_8UC1, or binary not CV_8UC1 of gray's size
  kBadThreshold,  // threshold outside 0..255
};

// Otsu's threshold of an 8-bit image: the same value cv::threshold(...,
// THRESH_OTSU) picks (between-class variance maximised, first maximum wins).
// Returns 0 for an empty or single-valued image. O(w h + 256), no allocation.
int otsu_threshold(const cv::Mat& gray) noexcept;

// Writes 255 / 0 into `binary` (must already be CV_8UC1, gray's size).
// `used_threshold` (optional) receives the threshold applied.
ThresholdStatus binarize(const cv::Mat& gray, const ThresholdConfig& config, cv::Mat& binary,
                         int* used_threshold = nullptr) noexcept;

}  // namespace coopnav::vision

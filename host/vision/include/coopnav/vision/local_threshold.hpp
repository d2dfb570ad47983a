// coopnav/vision/local_threshold.hpp — grayscale to binary against each
// pixel's local mean: the floor threshold for uneven lighting and a slow
// exposure drift, where one global threshold (fixed or Otsu's, threshold.hpp)
// marks a whole dim region as joints or loses the joints in a bright one.
//
// A pixel is set (kDarkIsSet) iff gray <= percent % of the mean of the
// block x block window around it (the image's edge rows and columns repeated
// outside it); kBrightIsSet: iff gray > percent % of it. In integers:
// 100 * gray * block^2 <= percent * window sum, so nothing is rounded.
// A ratio, not cv::adaptiveThreshold's difference (gray <= mean - C): light
// scales the gray levels, so a ratio is the same test in a dim and a bright
// region, and the edge of a shadow (a step of 40 %, say: the dark side at
// 0.75 of the window's mean) stays unset where joints (about 0.3 of the
// tiles' level) are set; a difference marks the shadow's edge as a joint.
// tests/host/vision test_floor_threshold holds it to OpenCV's box sums
// (cv::boxFilter, BORDER_REPLICATE) pixel for pixel.
//
// Memory: the padded integral image, (w + block) x (h + block) 32-bit sums
// (1.3 MB at 640x480 with a 31 px block), allocated once by the constructor.
// apply() is O(w h) whatever the block, never allocates, never throws:
// real-time safe.
#pragma once

#include <cstdint>

#include <opencv2/core.hpp>

#include "coopnav/vision/threshold.hpp"

namespace coopnav::vision {

// The configuration's choice (camera_floor.local_threshold): block_px 0
// means the global threshold; otherwise an odd block at full resolution.
struct LocalThresholdConfig {
  int block_px = 0;
  int percent = 60;
  bool enabled() const noexcept { return block_px > 0; }
};

class LocalMeanThreshold {
 public:
  // `block_px`: odd, 3..255; `percent`: 1..100. Throws std::invalid_argument
  // otherwise, or for an empty size (start-up only).
  LocalMeanThreshold(int width_px, int height_px, int block_px, int percent, Polarity polarity);

  // Writes 255 / 0 into `binary` (CV_8UC1, the constructor's size, as gray).
  ThresholdStatus apply(const cv::Mat& gray, cv::Mat& binary) noexcept;

  int block_px() const noexcept { return block_; }
  int percent() const noexcept { return percent_; }

 private:
  int width_, height_, block_, percent_;
  Polarity polarity_;
  cv::Mat sums_;  // CV_32SC1, (h + block) x (w + block): the padded image's integral
};

}  // namespace coopnav::vision

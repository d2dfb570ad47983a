#include "coopnav/vision/threshold.hpp"

#include <algorithm>
#include <array>
#include <cfloat>

namespace coopnav::vision {

int otsu_threshold(const cv::Mat& gray) noexcept {
  if (gray.type() != CV_8UC1 || gray.empty()) return 0;
  std::array<std::uint32_t, 256> histogram{};
  for (int y = 0; y < gray.rows; ++y) {
    const std::uint8_t* row = gray.ptr<std::uint8_t>(y);
    for (int x = 0; x < gray.cols; ++x) ++histogram[row[x]];
  }
  const double scale = 1.0 / (static_cast<double>(gray.rows) * gray.cols);
  double mu = 0.0;
  for (int i = 0; i < 256; ++i) mu += i * static_cast<double>(histogram[static_cast<std::size_t>(i)]);
  mu *= scale;
  // Same recursion (and the same skip of near-empty classes) as OpenCV's
  // getThreshVal_Otsu_8u, so both pick the same threshold.
  constexpr double kEps = static_cast<double>(FLT_EPSILON);
  double mu1 = 0.0, q1 = 0.0, max_sigma = 0.0;
  int best = 0;
  for (int i = 0; i < 256; ++i) {
    const double p_i = histogram[static_cast<std::size_t>(i)] * scale;
    mu1 *= q1;
    q1 += p_i;
    const double q2 = 1.0 - q1;
    if (std::min(q1, q2) < kEps || std::max(q1, q2) > 1.0 - kEps) continue;
    mu1 = (mu1 + i * p_i) / q1;
    const double mu2 = (mu - q1 * mu1) / q2;
    const double sigma = q1 * q2 * (mu1 - mu2) * (mu1 - mu2);
    if (sigma > max_sigma) {
      max_sigma = sigma;
      best = i;
    }
  }
  return best;
}

ThresholdStatus binarize(const cv::Mat& gray, const ThresholdConfig& config, cv::Mat& binary,
                         int* used_threshold) noexcept {
  if (gray.type() != CV_8UC1 || binary.type() != CV_8UC1 || binary.size() != gray.size()) {
    return ThresholdStatus::kWrongImage;
  }
  if (!config.use_otsu && (config.threshold < 0 || config.threshold > 255)) {
    return ThresholdStatus::kBadThreshold;
  }
  const int t = config.use_otsu ? otsu_threshold(gray) : config.threshold;
  const std::uint8_t set_if_above = config.polarity == Polarity::kBrightIsSet ? 255 : 0;
  const std::uint8_t set_if_below = static_cast<std::uint8_t>(255 - set_if_above);
  for (int y = 0; y < gray.rows; ++y) {
    const std::uint8_t* in = gray.ptr<std::uint8_t>(y);
    std::uint8_t* out = binary.ptr<std::uint8_t>(y);
    for (int x = 0; x < gray.cols; ++x) out[x] = in[x] > t ? set_if_above : set_if_below;
  }
  if (used_threshold != nullptr) *used_threshold = t;
  return ThresholdStatus::kOk;
}

}  // namespace coopnav::vision

#include "coopnav/vision/local_threshold.hpp"

#include <algorithm>
#include <stdexcept>

namespace coopnav::vision {

LocalMeanThreshold::LocalMeanThreshold(int width_px, int height_px, int block_px, int percent, Polarity polarity)
    : width_(width_px), height_(height_px), block_(block_px), percent_(percent), polarity_(polarity) {
  if (width_px <= 0 || height_px <= 0) throw std::invalid_argument("local threshold: empty image size");
  if (block_px < 3 || block_px > 255 || block_px % 2 == 0) {
    throw std::invalid_argument("local threshold: the block must be odd, 3..255 pixels");
  }
  if (percent < 1 || percent > 100) throw std::invalid_argument("local threshold: the percentage must be 1..100");
  // 255 * 255^2 < 2^31: the window sums fit; the whole padded sum may not,
  // but differences of unsigned wrap-around sums are exact.
  sums_.create(height_px + block_px, width_px + block_px, CV_32SC1);
}

ThresholdStatus LocalMeanThreshold::apply(const cv::Mat& gray, cv::Mat& binary) noexcept {
  if (gray.type() != CV_8UC1 || gray.cols != width_ || gray.rows != height_ || binary.type() != CV_8UC1 ||
      binary.size() != gray.size()) {
    return ThresholdStatus::kWrongImage;
  }
  const int r = block_ / 2;
  const int pw = width_ + 2 * r;  // the padded image (edges repeated) is pw x ph
  const int ph = height_ + 2 * r;
  // sums_(y, x) = sum of padded[0..y)[0..x), as uint32 (wrapping).
  auto* s = reinterpret_cast<std::uint32_t*>(sums_.data);
  const std::size_t stride = sums_.step1();
  std::fill(s, s + pw + 1, 0u);
  for (int y = 0; y < ph; ++y) {
    const std::uint8_t* in = gray.ptr<std::uint8_t>(std::clamp(y - r, 0, height_ - 1));
    const std::uint32_t* above = s + static_cast<std::size_t>(y) * stride;
    std::uint32_t* row = s + static_cast<std::size_t>(y + 1) * stride;
    row[0] = 0;
    std::uint32_t run = 0;
    for (int x = 0; x < pw; ++x) {
      run += in[std::clamp(x - r, 0, width_ - 1)];
      row[x + 1] = above[x + 1] + run;
    }
  }
  const std::uint64_t area_x100 = 100u * static_cast<std::uint64_t>(block_) * static_cast<std::uint64_t>(block_);
  const auto percent = static_cast<std::uint64_t>(percent_);
  const bool dark = polarity_ == Polarity::kDarkIsSet;
  for (int y = 0; y < height_; ++y) {
    const std::uint32_t* top = s + static_cast<std::size_t>(y) * stride;
    const std::uint32_t* bottom = s + static_cast<std::size_t>(y + block_) * stride;
    const std::uint8_t* in = gray.ptr<std::uint8_t>(y);
    std::uint8_t* out = binary.ptr<std::uint8_t>(y);
    for (int x = 0; x < width_; ++x) {
      const std::uint32_t sum = bottom[x + block_] - bottom[x] - top[x + block_] + top[x];
      const std::uint64_t lhs = area_x100 * in[x];
      const std::uint64_t rhs = percent * sum;
      const bool set = dark ? lhs <= rhs : lhs > rhs;
      out[x] = set ? 255 : 0;
    }
  }
  return ThresholdStatus::kOk;
}

}  // namespace coopnav::vision

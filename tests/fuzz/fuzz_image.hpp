// An image from the fuzzer's bytes, for the image pipeline targets of
// tests/fuzz. A binary PGM (P5, gray) or PPM (P6, colour) with maxval 255 is
// read as such, so the corpus holds real frames that any viewer opens
// (rendered by tests/fuzz/make_seed_frames.cpp); short pixel data is padded
// with zeros. Anything else fills an image of the fallback size with the
// bytes, repeated. Sizes are capped (kMaxSide) to bound the time per input.
// Harness code: allocates.
#pragma once

#include <cctype>
#include <cstddef>
#include <cstdint>
#include <cstring>

#include <opencv2/core.hpp>

namespace coopnav::fuzz {

inline constexpr int kMaxSide = 320;

namespace detail {

// One decimal header field of a PNM file (comments skipped); -1 when malformed.
inline long pnm_field(const std::uint8_t* data, std::size_t size, std::size_t& at) {
  for (;;) {
    while (at < size && std::isspace(data[at]) != 0) ++at;
    if (at < size && data[at] == '#') {
      while (at < size && data[at] != '\n') ++at;
      continue;
    }
    break;
  }
  long v = 0;
  std::size_t digits = 0;
  while (at < size && std::isdigit(data[at]) != 0 && digits < 6) {
    v = v * 10 + (data[at++] - '0');
    ++digits;
  }
  return digits == 0 ? -1 : v;
}

}  // namespace detail

// `type` CV_8UC1 or CV_8UC3: a P5 file gives gray, P6 colour; converted to `type` by
// repeating or dropping channels the simple way (the first channel), not by weighting.
inline cv::Mat image_from(const std::uint8_t* data, std::size_t size, int type, int fallback_w, int fallback_h) {
  const int channels = type == CV_8UC3 ? 3 : 1;
  if (size >= 2 && data[0] == 'P' && (data[1] == '5' || data[1] == '6')) {
    const int file_channels = data[1] == '6' ? 3 : 1;
    std::size_t at = 2;
    const long w = detail::pnm_field(data, size, at);
    const long h = detail::pnm_field(data, size, at);
    const long maxval = detail::pnm_field(data, size, at);
    if (w >= 1 && h >= 1 && w <= kMaxSide && h <= kMaxSide && maxval == 255 && at < size) {
      ++at;  // the single whitespace byte before the pixels
      cv::Mat image(static_cast<int>(h), static_cast<int>(w), type, cv::Scalar::all(0));
      for (int r = 0; r < image.rows; ++r) {
        for (int c = 0; c < image.cols; ++c) {
          for (int ch = 0; ch < channels; ++ch) {
            const int src_ch = file_channels == 3 ? ch : 0;
            const std::size_t i = at + static_cast<std::size_t>((r * image.cols + c) * file_channels + src_ch);
            image.ptr<std::uint8_t>(r)[c * channels + ch] = i < size ? data[i] : 0;
          }
        }
      }
      return image;
    }
  }
  cv::Mat image(fallback_h, fallback_w, type, cv::Scalar::all(0));
  if (size > 0) {
    const std::size_t total = image.total() * static_cast<std::size_t>(channels);
    std::uint8_t* p = image.ptr<std::uint8_t>(0);
    for (std::size_t i = 0; i < total; ++i) p[i] = data[i % size];
  }
  return image;
}

}  // namespace coopnav::fuzz

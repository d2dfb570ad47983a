#include "coopnav/vision/undistort_map.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace coopnav::vision {

namespace {
constexpr int kBits = 5;  // 1/32 px, cv::remap's INTER_BITS
constexpr int kTab = 1 << kBits;
}  // namespace

bool has_lens_distortion(const CameraIntrinsics& k) noexcept {
  return k.k1 != 0.0 || k.k2 != 0.0 || k.p1 != 0.0 || k.p2 != 0.0 || k.k3 != 0.0;
}

CameraIntrinsics pinhole_part(const CameraIntrinsics& k) noexcept {
  CameraIntrinsics p = k;
  p.k1 = p.k2 = p.p1 = p.p2 = p.k3 = 0.0;
  return p;
}

CameraIntrinsics decimated_pinhole(const CameraIntrinsics& k, int decimation) noexcept {
  CameraIntrinsics p = pinhole_part(k);
  const double d = decimation, half = 0.5 * (d - 1.0);
  p.fx = k.fx / d;
  p.fy = k.fy / d;
  p.skew = k.skew / d;
  p.cx = (k.cx - half) / d;
  p.cy = (k.cy - half) / d;
  p.width_px = k.width_px / decimation;
  p.height_px = k.height_px / decimation;
  return p;
}

Eigen::Matrix3d decimation_matrix(int decimation) noexcept {
  const double d = decimation, half = 0.5 * (d - 1.0);
  Eigen::Matrix3d S;
  S << d, 0.0, half, 0.0, d, half, 0.0, 0.0, 1.0;
  return S;
}

UndistortMap::UndistortMap(const CameraIntrinsics& k, std::uint8_t fill, int decimation)
    : src_width_(k.width_px),
      src_height_(k.height_px),
      width_(decimation >= 1 ? k.width_px / decimation : 0),
      height_(decimation >= 1 ? k.height_px / decimation : 0),
      fill_(fill) {
  if (decimation < 1 || decimation > 8 || width_ < 1 || height_ < 1 || src_width_ > 32767 || src_height_ > 32767 ||
      !(k.fx > 0.0) || !(k.fy > 0.0)) {
    throw std::invalid_argument(
        "undistort map: image size must be 1..32767 (and at least the decimation), decimation 1..8, fx, fy positive");
  }
  const double d = decimation, half = 0.5 * (d - 1.0);
  for (int b = 0; b < kTab; ++b) {
    for (int a = 0; a < kTab; ++a) {
      auto& w = weights_[static_cast<std::size_t>(b * kTab + a)];
      w[0] = static_cast<std::uint16_t>((kTab - a) * (kTab - b));
      w[1] = static_cast<std::uint16_t>(a * (kTab - b));
      w[2] = static_cast<std::uint16_t>((kTab - a) * b);
      w[3] = static_cast<std::uint16_t>(a * b);
    }
  }
  const std::size_t n = static_cast<std::size_t>(width_) * static_cast<std::size_t>(height_);
  x0_.resize(n);
  y0_.resize(n);
  frac_.resize(n);
  std::size_t i = 0;
  for (int v = 0; v < height_; ++v) {
    for (int u = 0; u < width_; ++u, ++i) {
      // Output pixel -> full-resolution pixel -> its ray (pinhole, skew as K) -> distorted pixel of the input.
      const double uf = d * u + half, vf = d * v + half;
      const double yn = (vf - k.cy) / k.fy;
      const double xn = (uf - k.cx - k.skew * yn) / k.fx;
      const Eigen::Vector2d dn = distort_normalized(k, {xn, yn});
      const double ud = k.fx * dn.x() + k.skew * dn.y() + k.cx, vd = k.fy * dn.y() + k.cy;
      // As cv::convertMaps to CV_16SC2: round to 1/32 px, split integer and fraction.
      const double lim = 30000.0;
      const long iu = std::lround(std::clamp(ud, -lim, lim) * kTab);
      const long iv = std::lround(std::clamp(vd, -lim, lim) * kTab);
      x0_[i] = static_cast<std::int16_t>(iu >> kBits);
      y0_[i] = static_cast<std::int16_t>(iv >> kBits);
      frac_[i] = static_cast<std::uint16_t>(((iv & (kTab - 1)) << kBits) | (iu & (kTab - 1)));
    }
  }
}

bool UndistortMap::apply(const cv::Mat& src, cv::Mat& dst, int row_begin, int row_end) const noexcept {
  if (src.type() != CV_8UC1 || dst.type() != CV_8UC1 || src.cols != src_width_ || src.rows != src_height_ ||
      dst.cols != width_ || dst.rows != height_ || src.data == dst.data) {
    return false;
  }
  row_begin = std::clamp(row_begin, 0, height_);
  row_end = std::clamp(row_end, row_begin, height_);
  const int w = src_width_, h = src_height_;  // the source's bounds
  const auto at = [&](int x, int y) -> int {
    return (x >= 0 && x < w && y >= 0 && y < h) ? src.ptr<std::uint8_t>(y)[x] : fill_;
  };
  for (int v = row_begin; v < row_end; ++v) {
    std::uint8_t* out = dst.ptr<std::uint8_t>(v);
    const std::size_t base = static_cast<std::size_t>(v) * static_cast<std::size_t>(width_);
    const std::int16_t* xs = x0_.data() + base;
    const std::int16_t* ys = y0_.data() + base;
    const std::uint16_t* fr = frac_.data() + base;
    for (int u = 0; u < width_; ++u) {
      const int x = xs[u], y = ys[u];
      const auto& wt = weights_[fr[u]];
      int p00, p01, p10, p11;
      if (x >= 0 && y >= 0 && x + 1 < w && y + 1 < h) {
        const std::uint8_t* r0 = src.ptr<std::uint8_t>(y) + x;
        const std::uint8_t* r1 = src.ptr<std::uint8_t>(y + 1) + x;
        p00 = r0[0];
        p01 = r0[1];
        p10 = r1[0];
        p11 = r1[1];
      } else {
        p00 = at(x, y);
        p01 = at(x + 1, y);
        p10 = at(x, y + 1);
        p11 = at(x + 1, y + 1);
      }
      const int s = wt[0] * p00 + wt[1] * p01 + wt[2] * p10 + wt[3] * p11;
      out[u] = static_cast<std::uint8_t>((s + 512) >> 10);
    }
  }
  return true;
}

}  // namespace coopnav::vision

#include "coopnav/vision/hough.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>

#include "coopnav/vision/image_line.hpp"

namespace coopnav::vision {
namespace {

constexpr int kMaxImageSidePx = 4096;
constexpr int kMaxRunBins = 64;         // bound of the half-maximum run walked by refine()
constexpr int kContrastHalfWindow = 2;  // cells averaged on each side by the contrast test

void require(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument("HoughConfig: " + what);
}

}  // namespace

HoughDetector::HoughDetector(const HoughConfig& c) : config_(c) {
  require(c.width_px >= 1 && c.width_px <= kMaxImageSidePx && c.height_px >= 1 && c.height_px <= kMaxImageSidePx,
          "image size must be 1..4096 px (width_px=" + std::to_string(c.width_px) +
              ", height_px=" + std::to_string(c.height_px) + ")");
  require(c.rho_resolution_px >= 0.1 && c.rho_resolution_px <= 64.0, "rho_resolution_px must be in [0.1, 64]");
  require(c.theta_bins >= 8 && c.theta_bins <= 3600, "theta_bins must be in [8, 3600]");
  require(c.vote_threshold >= 1, "vote_threshold must be >= 1");
  require(c.nms_rho_bins >= 1 && c.nms_theta_bins >= 1, "NMS half-windows must be >= 1");
  require(c.contrast_offset_rho_bins >= 0, "contrast_offset_rho_bins must be >= 0");
  require(c.min_contrast >= 0.0 && c.min_contrast <= 1.0, "min_contrast must be in [0, 1]");
  require(c.max_set_fraction > 0.0 && c.max_set_fraction <= 1.0, "max_set_fraction must be in (0, 1]");
  // A cell collects at most (rho_res sqrt(2) + 1) pixels per column (or row).
  const double worst_votes = (c.rho_resolution_px * std::numbers::sqrt2 + 1.0) * std::max(c.width_px, c.height_px);
  require(worst_votes < 65535.0, "rho_resolution_px too coarse for 16-bit vote counters");

  rho_bins_ = static_cast<int>(std::lround((2.0 * (c.width_px + c.height_px) + 1.0) / c.rho_resolution_px));
  require(rho_bins_ <= 65535, "too many rho bins (2 (w + h) / rho_resolution_px must be < 65535)");
  theta_res_rad_ = std::numbers::pi / c.theta_bins;
  cos_scaled_.resize(static_cast<std::size_t>(c.theta_bins));
  sin_scaled_.resize(static_cast<std::size_t>(c.theta_bins));
  row_lo_.resize(static_cast<std::size_t>(c.theta_bins));
  row_hi_.resize(static_cast<std::size_t>(c.theta_bins));
  const double centre = 0.5 * (rho_bins_ - 1);
  for (int n = 0; n < c.theta_bins; ++n) {
    const std::size_t i = static_cast<std::size_t>(n);
    const double theta = n * theta_res_rad_;
    const double cs = std::cos(theta) / c.rho_resolution_px, sn = std::sin(theta) / c.rho_resolution_px;
    cos_scaled_[i] = static_cast<float>(cs);
    sin_scaled_[i] = static_cast<float>(sn);
    // Cells a pixel can reach at this angle: rho of the image corners, plus a
    // margin for rounding. Cells outside stay 0 forever, so only this range is
    // cleared and scanned each frame.
    const double xs_corner[2] = {0.0, c.width_px - 1.0}, ys_corner[2] = {0.0, c.height_px - 1.0};
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (const double x : xs_corner) {
      for (const double y : ys_corner) {
        lo = std::min(lo, x * cs + y * sn);
        hi = std::max(hi, x * cs + y * sn);
      }
    }
    row_lo_[i] = std::max(0, static_cast<int>(std::floor(lo + centre)) - 2);
    row_hi_[i] = std::min(rho_bins_ - 1, static_cast<int>(std::ceil(hi + centre)) + 2);
  }
  accumulator_.assign(static_cast<std::size_t>(c.theta_bins) * static_cast<std::size_t>(rho_bins_), 0);
  const std::size_t pixels = static_cast<std::size_t>(c.width_px) * static_cast<std::size_t>(c.height_px);
  xs_f_.resize(pixels);
  ys_f_.resize(pixels);
  cells_.resize(2 * pixels);
}

int HoughDetector::votes(int theta_bin, int rho_bin) const noexcept { return cell(theta_bin, rho_bin); }

int HoughDetector::cell(int n, int r) const noexcept {
  const int nb = config_.theta_bins;
  if (n < 0 || n >= nb) {
    // theta + pi is the same line with rho negated: r -> (rho_bins - 1) - r.
    n = n < 0 ? n + nb : n - nb;
    r = (rho_bins_ - 1) - r;
    if (n < 0 || n >= nb) return 0;
  }
  if (r < 0 || r >= rho_bins_) return 0;
  return accumulator_[static_cast<std::size_t>(n) * static_cast<std::size_t>(rho_bins_) + static_cast<std::size_t>(r)];
}

void HoughDetector::collect_set_pixels(const cv::Mat& binary) noexcept {
  std::size_t count = 0;
  const int w = config_.width_px;
  for (int y = 0; y < config_.height_px; ++y) {
    const std::uint8_t* row = binary.ptr<std::uint8_t>(y);
    int x = 0;
    // Skip empty stretches eight pixels at a time.
    for (; x + 8 <= w; x += 8) {
      std::uint64_t word;
      std::memcpy(&word, row + x, sizeof word);
      if (word == 0) continue;
      for (int i = x; i < x + 8; ++i) {
        if (row[i] != 0) {
          xs_f_[count] = static_cast<float>(i);
          ys_f_[count] = static_cast<float>(y);
          ++count;
        }
      }
    }
    for (; x < w; ++x) {
      if (row[x] != 0) {
        xs_f_[count] = static_cast<float>(x);
        ys_f_[count] = static_cast<float>(y);
        ++count;
      }
    }
  }
  pixel_count_ = count;
}

void HoughDetector::vote() noexcept {
  // Eq. 2.9 / 3.18: r = round(x cos + y sin) / rho_res + centre, in float as
  // cv::HoughLines does. Angle-major, two angle rows at a time: one
  // vectorisable pass computes every set pixel's cell in both rows, a second
  // increments them (two independent update chains); the two rows (a few kB)
  // stay hot in L1.
  const float centre_plus_half = static_cast<float>((rho_bins_ - 1) / 2) + 0.5f;
  const float* xs = xs_f_.data();
  const float* ys = ys_f_.data();
  const std::size_t count = pixel_count_;
  std::uint16_t* cells_a = cells_.data();
  std::uint16_t* cells_b = cells_.data() + count;
  const std::size_t bins = static_cast<std::size_t>(rho_bins_);
  const int nb = config_.theta_bins;
  for (int n = 0; n < nb; n += 2) {
    const std::size_t na = static_cast<std::size_t>(n);
    const bool pair = n + 1 < nb;  // false for the last row of an odd theta_bins
    const std::size_t nbb = static_cast<std::size_t>(pair ? n + 1 : n);
    std::uint16_t* row_a = accumulator_.data() + na * bins;
    std::uint16_t* row_b = accumulator_.data() + nbb * bins;
    std::fill(row_a + row_lo_[na], row_a + row_hi_[na] + 1, std::uint16_t{0});
    if (pair) std::fill(row_b + row_lo_[nbb], row_b + row_hi_[nbb] + 1, std::uint16_t{0});
    const float ca = cos_scaled_[na], sa = sin_scaled_[na], cb = cos_scaled_[nbb], sb = sin_scaled_[nbb];
    // The sums are >= 0 (centre exceeds any |rho| / rho_res), so truncation rounds.
    for (std::size_t i = 0; i < count; ++i) {
      cells_a[i] = static_cast<std::uint16_t>(xs[i] * ca + ys[i] * sa + centre_plus_half);
      cells_b[i] = static_cast<std::uint16_t>(xs[i] * cb + ys[i] * sb + centre_plus_half);
    }
    if (pair) {
      for (std::size_t i = 0; i < count; ++i) {
        ++row_a[cells_a[i]];
        ++row_b[cells_b[i]];
      }
    } else {
      for (std::size_t i = 0; i < count; ++i) ++row_a[cells_a[i]];
    }
  }
}

bool HoughDetector::is_peak(int n, int r, int v) const noexcept {
  for (int dn = -config_.nms_theta_bins; dn <= config_.nms_theta_bins; ++dn) {
    for (int dr = -config_.nms_rho_bins; dr <= config_.nms_rho_bins; ++dr) {
      if (dn == 0 && dr == 0) continue;
      const int q = cell(n + dn, r + dr);
      // Ties go to the cell that comes first in (theta, rho) order, as cv::HoughLines.
      const bool precedes = dn < 0 || (dn == 0 && dr < 0);
      if (precedes ? q >= v : q > v) return false;
    }
  }
  return true;
}

bool HoughDetector::passes_contrast(int n, int r, int v) const noexcept {
  const int d = config_.contrast_offset_rho_bins;
  if (d == 0) return true;
  // Mean of a few cells on each side: a single cell would alias (near 45 deg a
  // rho bin collects one or two pixel diagonals in turn).
  auto side_mean = [&](int centre) {
    int sum = 0;
    for (int i = -kContrastHalfWindow; i <= kContrastHalfWindow; ++i) sum += cell(n, centre + i);
    return static_cast<double>(sum) / (2 * kContrastHalfWindow + 1);
  };
  const double side = std::max(side_mean(r - d), side_mean(r + d));
  return v - side >= config_.min_contrast * v;
}

HoughLine HoughDetector::refine(int n, int r, int v) const noexcept {
  const double centre = 0.5 * (rho_bins_ - 1);
  const double rho_res = config_.rho_resolution_px;
  HoughLine line;
  line.votes = v;
  line.theta_bin = n;
  line.rho_bin = r;
  line.bin_theta_rad = n * theta_res_rad_;
  line.bin_rho_px = (r - centre) * rho_res;

  // rho: vote-weighted centre of the run of cells >= v / 2 in row n.
  int lo = r, hi = r;
  while (r - lo < kMaxRunBins && 2 * cell(n, lo - 1) >= v) --lo;
  while (hi - r < kMaxRunBins && 2 * cell(n, hi + 1) >= v) ++hi;
  double sum_w = 0.0, sum_wr = 0.0;
  for (int i = lo; i <= hi; ++i) {
    const double w = cell(n, i);
    sum_w += w;
    sum_wr += w * i;
  }
  const double rho_px = (sum_wr / sum_w - centre) * rho_res;

  // theta: parabola through the best cells of rows n - 1, n, n + 1 near the run.
  int best_minus = 0, best_plus = 0;
  for (int i = lo - 2; i <= hi + 2; ++i) {
    best_minus = std::max(best_minus, cell(n - 1, i));
    best_plus = std::max(best_plus, cell(n + 1, i));
  }
  const double denom = best_minus - 2.0 * v + best_plus;
  double offset_bins = denom < 0.0 ? 0.5 * (best_minus - best_plus) / denom : 0.0;
  offset_bins = std::clamp(offset_bins, -0.5, 0.5);
  const double theta_bin_rad = n * theta_res_rad_;
  const double dtheta_rad = offset_bins * theta_res_rad_;

  // Moving theta by dtheta moves rho by t dtheta, t the tangential coordinate of
  // the visible segment's midpoint (d rho / d theta of a point p is p . d).
  double t_mid = 0.0;
  Eigen::Vector2d p0, p1;
  if (clip_line_to_image(rho_px, theta_bin_rad, config_.width_px, config_.height_px, p0, p1)) {
    const Eigen::Vector2d mid = 0.5 * (p0 + p1);
    t_mid = -mid.x() * std::sin(theta_bin_rad) + mid.y() * std::cos(theta_bin_rad);
  }
  line.theta_rad = theta_bin_rad + dtheta_rad;
  line.rho_px = rho_px + t_mid * dtheta_rad;
  return line;
}

void HoughDetector::find_peaks(HoughLines& out) const noexcept {
  out.lines.clear();
  out.dropped = 0;
  const int threshold = config_.vote_threshold;
  for (int n = 0; n < config_.theta_bins; ++n) {
    const std::uint16_t* row = accumulator_.data() + static_cast<std::size_t>(n) * static_cast<std::size_t>(rho_bins_);
    const int r_end = row_hi_[static_cast<std::size_t>(n)];
    for (int r = row_lo_[static_cast<std::size_t>(n)]; r <= r_end; ++r) {
      const int v = row[r];
      if (v <= threshold) continue;
      if (!is_peak(n, r, v) || !passes_contrast(n, r, v)) continue;
      // Insert into the fixed-capacity list, strongest first (ties: scan order).
      std::size_t pos = out.lines.size();
      while (pos > 0 && out.lines[pos - 1].votes < v) --pos;
      if (pos >= kMaxLinesPerFrame) {
        ++out.dropped;
        continue;
      }
      if (out.lines.full()) {
        out.lines.pop_back();  // the weakest falls off the end
        ++out.dropped;
      }
      out.lines.insert(pos, refine(n, r, v));
    }
  }
}

HoughStatus HoughDetector::detect(const cv::Mat& binary, HoughLines& out) noexcept {
  out.lines.clear();
  out.dropped = 0;
  if (binary.type() != CV_8UC1 || binary.cols != config_.width_px || binary.rows != config_.height_px) {
    return HoughStatus::kWrongImage;
  }
  collect_set_pixels(binary);
  const double total = static_cast<double>(config_.width_px) * config_.height_px;
  if (static_cast<double>(pixel_count_) > config_.max_set_fraction * total) {
    return HoughStatus::kTooManySetPixels;
  }
  vote();
  find_peaks(out);
  return HoughStatus::kOk;
}

}  // namespace coopnav::vision

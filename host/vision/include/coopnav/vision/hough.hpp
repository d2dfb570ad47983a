// coopnav/vision/hough.hpp — Hough transform for straight lines in the normal
// parametrisation rho = x cos(theta) + y sin(theta) (Eq. 2.9 / 3.18), on a
// binary image (thesis §3.4.1).
//
// Conventions are cv::HoughLines's, so the two can be compared bin for bin:
// pixel (x = column, y = row) with the origin at the centre of the top-left
// pixel, theta in [0, pi) in theta_bins steps of pi / theta_bins, rho signed in
// steps of rho_resolution_px, accumulator index r = round(rho / rho_res) +
// (rho_bins - 1) / 2 with rho_bins = round((2 (w + h) + 1) / rho_res).
//
// Memory: the accumulator (theta_bins x rho_bins uint16_t, angle-major), a
// set-pixel list (w x h x 2 float) and a cell scratch (w x h x 2 uint16_t) are
// allocated once by the constructor, e.g. 0.4 MB + 2.5 MB + 1.2 MB at 640 x 480. detect() does not
// allocate, throw or block: it is real-time safe.
// Complexity of detect(): O(w h) to collect set pixels + O(set pixels x
// theta_bins) voting + O(theta_bins x reachable rho bins) clearing and peak
// search (only the cells a pixel of the image can reach, ~1/3 of rho_bins).
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include <opencv2/core.hpp>

#include "coopnav/shared/fixed_vector.hpp"

namespace coopnav::vision {

// Capacity of a frame's line list: lines beyond it (the weakest) are dropped
// and counted in HoughLines::dropped.
inline constexpr std::size_t kMaxLinesPerFrame = 32;

struct HoughConfig {
  int width_px = 0;
  int height_px = 0;
  double rho_resolution_px = 1.0;  // rho bin size (cv::HoughLines `rho`)
  int theta_bins = 180;            // theta bin size pi / theta_bins (cv::HoughLines `theta`)
  // A peak needs votes > vote_threshold (cv::HoughLines `threshold`, same meaning).
  int vote_threshold = 40;
  // Non-maximum suppression: a peak is the maximum of the window of +-nms_rho_bins
  // x +-nms_theta_bins around it (ties go to the first cell in (theta, rho) order,
  // as in cv::HoughLines; the window wraps at theta = 0 / pi with rho mirrored).
  int nms_rho_bins = 4;
  int nms_theta_bins = 4;
  // Contrast test (rejects uniform and noise frames): a peak must exceed the
  // mean votes of the 5 cells centred at rho +- contrast_offset_rho_bins (same
  // theta, the larger side) by at least min_contrast x its own votes. The offset must exceed half the widest line
  // in pixels. 0 disables the test.
  int contrast_offset_rho_bins = 8;
  double min_contrast = 0.5;
  // A frame with more than this fraction of pixels set is not a line image
  // (e.g. all white): detect() returns kTooManySetPixels and no lines.
  double max_set_fraction = 0.5;
};

struct HoughLine {
  double rho_px = 0;     // refined to sub-bin precision (see detect())
  double theta_rad = 0;  // refined, in [-theta_res / 2, pi)
  int votes = 0;         // votes of the peak cell (the thesis's confidence)
  int rho_bin = 0;       // accumulator cell of the peak
  int theta_bin = 0;
  // The peak cell's own (unrefined) parameters, as cv::HoughLines reports them.
  double bin_rho_px = 0;
  double bin_theta_rad = 0;
};

// Fixed-capacity result, sorted by votes (strongest first).
struct HoughLines {
  FixedVector<HoughLine, kMaxLinesPerFrame> lines;
  std::size_t dropped = 0;  // peaks beyond kMaxLinesPerFrame (weakest), not in `lines`
};

enum class HoughStatus {
  kOk,                // lines filled (maybe none)
  kWrongImage,        // not CV_8UC1 or not width_px x height_px: count = 0
  kTooManySetPixels,  // set fraction > max_set_fraction: count = 0
};

class HoughDetector {
 public:
  // Allocates everything. Throws std::invalid_argument (start-up error) when a
  // size, resolution or threshold is out of range: 1 <= w, h <= 4096,
  // rho_resolution_px in [0.1, 64], theta_bins in [8, 3600], vote_threshold >= 1,
  // NMS half-windows >= 1, min_contrast in [0, 1], max_set_fraction in (0, 1],
  // and both the worst-case cell count and rho_bins must fit 16 bits.
  explicit HoughDetector(const HoughConfig& config);

  // Lines of a binary image (non-zero = set), width_px x height_px, CV_8UC1.
  // Real-time safe: no allocation, no exceptions, no locks. Not re-entrant
  // (one detector per thread).
  // Refinement: rho is the vote-weighted centre of the run of cells >= half the
  // peak's votes in the peak's row (the centre of a thick line), theta the
  // parabolic interpolation of the best cells of the neighbouring rows.
  HoughStatus detect(const cv::Mat& binary, HoughLines& out) noexcept;

  const HoughConfig& config() const noexcept { return config_; }
  int rho_bins() const noexcept { return rho_bins_; }
  double theta_resolution_rad() const noexcept { return theta_res_rad_; }
  // Votes of a cell after the last detect() (for tests and diagnostics).
  int votes(int theta_bin, int rho_bin) const noexcept;
  // Number of set pixels seen by the last detect().
  std::size_t set_pixel_count() const noexcept { return pixel_count_; }

 private:
  void collect_set_pixels(const cv::Mat& binary) noexcept;
  void vote() noexcept;
  void find_peaks(HoughLines& out) const noexcept;
  bool is_peak(int n, int r, int v) const noexcept;
  bool passes_contrast(int n, int r, int v) const noexcept;
  HoughLine refine(int n, int r, int v) const noexcept;
  int cell(int n, int r) const noexcept;  // votes with theta wrap-around and zero outside

  HoughConfig config_;
  int rho_bins_ = 0;
  double theta_res_rad_ = 0;
  std::vector<float> cos_scaled_;  // cos(theta_n) / rho_res
  std::vector<float> sin_scaled_;
  std::vector<int> row_lo_, row_hi_;        // reachable rho cells per theta row
  std::vector<std::uint16_t> accumulator_;  // [theta_bin][rho_bin]
  std::vector<float> xs_f_, ys_f_;          // set pixels of the frame
  std::vector<std::uint16_t> cells_;        // per set pixel: its cell in the two current rows
  std::size_t pixel_count_ = 0;
};

}  // namespace coopnav::vision

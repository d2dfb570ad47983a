// coopnav/telemetry/time_plot.hpp — one panel of named series over a time
// axis (the manner of thesis Figs. 4.16–4.21: a quantity against t (s), true
// vs estimated), drawn with OpenCV: frame, grid, "nice" ticks (1, 2, 5 × 10^k)
// with labels, axis labels, a legend to the right of the plot area. A NaN
// value is a gap: the line is broken there. Panels of the same width stack
// into one image (stack_panels) to share a time axis: give each the same
// set_time_range.
//
// Axis ranges: time from set_time_range, else from the series' finite times;
// values from the finite values inside the time range, padded by 3 % and
// widened to whole tick steps (a flat series gets a small band around its
// value). No data at all gives t ∈ [0, 1] and v about [0, 1].
//
// NOT real-time code: series are copied into std::vectors, render() allocates
// the canvas. Memory O(points); render O(pixels + points).
#pragma once

#include <string>
#include <vector>

#include <opencv2/core.hpp>

namespace coopnav::telemetry {

// Ticks covering [lo, hi]: first (a multiple of step, ≤ lo), step, count (first + (count-1)·step ≥ hi).
struct AxisTicks {
  double first = 0.0;
  double step = 1.0;
  int count = 2;
  double last() const noexcept { return first + step * (count - 1); }
};
// About target_count intervals of a 1-, 2- or 5-times-a-power-of-ten step. Requires hi > lo, both finite
// (std::invalid_argument otherwise). O(1).
AxisTicks nice_ticks(double lo, double hi, int target_count = 5);

class TimePlot {
 public:
  // Canvas size of this panel in pixels (legend and labels included). Throws std::invalid_argument when
  // the plot area would be smaller than 50 × 30 pixels.
  TimePlot(std::string y_label, int width_px = 1000, int height_px = 260);

  // t_s and values must have the same size (std::invalid_argument otherwise). An empty label keeps the
  // series out of the legend.
  void add_series(const std::string& label, std::vector<double> t_s, std::vector<double> values, const cv::Scalar& bgr,
                  int thickness_px = 2);
  // Fixes the time axis (for panels stacked over one time axis); requires t_max_s > t_min_s.
  void set_time_range(double t_min_s, double t_max_s);
  void set_title(const std::string& title) { title_ = title; }
  void set_time_label(const std::string& label) { time_label_ = label; }

  cv::Mat render() const;  // CV_8UC3, width_px × height_px
  // Throws std::runtime_error naming the path when the file cannot be written.
  void save_png(const std::string& path) const;

  // Pixel of (t, v) in the rendered canvas with the current data's axes (v up).
  cv::Point to_pixel(double t_s, double value) const;
  // The axes render() draws (ticks cover the ranges; the plot area spans first..last of each).
  AxisTicks time_ticks() const;
  AxisTicks value_ticks() const;

 private:
  struct Series {
    std::string label;
    std::vector<double> t_s, values;
    cv::Scalar bgr;
    int thickness_px;
  };
  cv::Rect plot_area() const;
  void time_range(double& lo, double& hi) const;

  std::string y_label_;
  int width_px_, height_px_;
  std::vector<Series> series_;
  bool time_fixed_ = false;
  double t_min_s_ = 0.0, t_max_s_ = 1.0;
  std::string title_;
  std::string time_label_ = "t (s)";
};

// Panels of equal width, top to bottom, in one image (std::invalid_argument when widths differ or the
// list is empty).
cv::Mat stack_panels(const std::vector<cv::Mat>& panels);
// Writes an image as PNG; throws std::runtime_error naming the path on failure.
void write_png(const std::string& path, const cv::Mat& image);

}  // namespace coopnav::telemetry

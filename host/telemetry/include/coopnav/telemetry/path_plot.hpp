// coopnav/telemetry/path_plot.hpp — top-view plots of robot paths and floor
// lines in a planar frame, drawn with OpenCV and saved as PNG (the manner of
// thesis Figs. 3.7 / 3.8: lines, true vs estimated trajectory). Reusable for
// any number of paths (e.g. both robots of a mission).
//
// NOT real-time code: allocates the canvas; O(pixels + points), the canvas at
// most 20000 px a side and the grid at most 40 lines per axis whatever the
// extent; coordinates beyond 100 km (or not finite) are refused
// (std::invalid_argument).
#pragma once

#include <string>
#include <vector>

#include <opencv2/core.hpp>

namespace coopnav::telemetry {

struct PlotPoint {
  double x_m = 0.0, y_m = 0.0;
};

class PathPlot {
 public:
  // Frame rectangle shown (metres) and the canvas width in pixels (height
  // follows the aspect). Throws std::invalid_argument for an empty or
  // non-finite rectangle, one beyond 100 km, or a canvas over 20000 px a side.
  PathPlot(double x_min_m, double x_max_m, double y_min_m, double y_max_m, int width_px = 800);

  // Line ρ = x cos α + y sin α, clipped to the rectangle.
  void add_line(double rho_m, double alpha_rad, const cv::Scalar& bgr, int thickness_px, const std::string& label);
  void add_path(const std::vector<PlotPoint>& points, const cv::Scalar& bgr, int thickness_px,
                const std::string& label);
  void set_title(const std::string& title) { title_ = title; }

  // Renders grid, items and legend. Throws std::runtime_error when the file cannot be written.
  cv::Mat render() const;
  void save_png(const std::string& path) const;

  cv::Point to_pixel(double x_m, double y_m) const;

 private:
  struct Item {
    std::vector<PlotPoint> points;  // a path, or the two ends of a clipped line
    cv::Scalar bgr;
    int thickness_px;
    std::string label;
  };
  double x_min_m_, x_max_m_, y_min_m_, y_max_m_;
  int width_px_, height_px_;
  double scale_px_per_m_;
  std::vector<Item> items_;
  std::string title_;
};

}  // namespace coopnav::telemetry

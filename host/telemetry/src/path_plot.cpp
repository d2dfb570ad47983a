#include "coopnav/telemetry/path_plot.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

namespace coopnav::telemetry {

namespace {
constexpr int kMarginPx = 50;
constexpr double kMaxExtentM = 100'000.0;  // a plot wider than 100 km is a bad input, not a mission
constexpr int kMaxGridLines = 40;          // per axis, whatever the extent

// 0.5 m, or the smallest of 1, 2, 5 x 10^k m that keeps the grid within kMaxGridLines.
double grid_step_m(double extent_m) {
  double step = 0.5;
  for (int i = 0; extent_m / step > kMaxGridLines && i < 64; ++i) {
    const double decade = std::pow(10.0, std::floor(std::log10(step)));
    const double m = step / decade;
    step = (m < 1.5 ? 2.0 : m < 3.5 ? 5.0 : 10.0) * decade;
  }
  return step;
}

// Grid lines at multiples of `step` within [lo, hi], labelled at whole labels.
template <class Draw>
void for_each_grid_line(double lo, double hi, double step, Draw draw) {
  const double first = std::ceil(lo / step) * step;
  for (int i = 0; i <= kMaxGridLines + 1; ++i) {
    const double v = first + i * step;
    if (v > hi) break;
    draw(v);
  }
}
}  // namespace

PathPlot::PathPlot(double x_min_m, double x_max_m, double y_min_m, double y_max_m, int width_px)
    : x_min_m_(x_min_m), x_max_m_(x_max_m), y_min_m_(y_min_m), y_max_m_(y_max_m), width_px_(width_px) {
  if (!(x_max_m > x_min_m) || !(y_max_m > y_min_m) || width_px < 2 * kMarginPx + 10)
    throw std::invalid_argument("PathPlot: empty rectangle or canvas too small");
  if (!(std::abs(x_min_m) <= kMaxExtentM && std::abs(x_max_m) <= kMaxExtentM && std::abs(y_min_m) <= kMaxExtentM &&
        std::abs(y_max_m) <= kMaxExtentM))
    throw std::invalid_argument("PathPlot: coordinates beyond 100 km (or not finite): nothing to plot");
  if (width_px > 20'000) throw std::invalid_argument("PathPlot: canvas wider than 20000 px");
  scale_px_per_m_ = (width_px - 2 * kMarginPx) / (x_max_m - x_min_m);
  const double height = (y_max_m - y_min_m) * scale_px_per_m_;
  if (!(height <= 20'000.0)) throw std::invalid_argument("PathPlot: canvas taller than 20000 px (extent too narrow)");
  height_px_ = static_cast<int>(std::lround(height)) + 2 * kMarginPx;
}

cv::Point PathPlot::to_pixel(double x_m, double y_m) const {
  return {static_cast<int>(std::lround(kMarginPx + (x_m - x_min_m_) * scale_px_per_m_)),
          static_cast<int>(std::lround(height_px_ - kMarginPx - (y_m - y_min_m_) * scale_px_per_m_))};
}

void PathPlot::add_line(double rho_m, double alpha_rad, const cv::Scalar& bgr, int thickness_px,
                        const std::string& label) {
  // Point of the line closest to the origin and its direction; extend past the rectangle (drawing clips).
  const double c = std::cos(alpha_rad), s = std::sin(alpha_rad);
  const double span_m = 2.0 * (std::abs(x_max_m_) + std::abs(x_min_m_) + std::abs(y_max_m_) + std::abs(y_min_m_)) + 1.0;
  items_.push_back(
      {{{rho_m * c - span_m * s, rho_m * s + span_m * c}, {rho_m * c + span_m * s, rho_m * s - span_m * c}},
       bgr,
       thickness_px,
       label});
}

void PathPlot::add_path(const std::vector<PlotPoint>& points, const cv::Scalar& bgr, int thickness_px,
                        const std::string& label) {
  items_.push_back({points, bgr, thickness_px, label});
}

cv::Mat PathPlot::render() const {
  cv::Mat img(height_px_, width_px_, CV_8UC3, cv::Scalar(255, 255, 255));
  // Grid every 0.5 m, labelled every 1 m (coarser for large extents: at most
  // kMaxGridLines lines per axis, so the loop is bounded whatever the input).
  const double step = grid_step_m(std::max(x_max_m_ - x_min_m_, y_max_m_ - y_min_m_));
  const double label_every = step < 1.0 ? 1.0 : step;
  const auto labelled = [&](double v) { return std::abs(std::remainder(v, label_every)) < 1e-9 * label_every; };
  for_each_grid_line(x_min_m_, x_max_m_, step, [&](double x) {
    cv::line(img, to_pixel(x, y_min_m_), to_pixel(x, y_max_m_), cv::Scalar(225, 225, 225), 1);
    if (labelled(x))
      cv::putText(img, cv::format("%.0f", x), to_pixel(x, y_min_m_) + cv::Point(-5, 18), cv::FONT_HERSHEY_SIMPLEX, 0.45,
                  cv::Scalar(90, 90, 90), 1, cv::LINE_AA);
  });
  for_each_grid_line(y_min_m_, y_max_m_, step, [&](double y) {
    cv::line(img, to_pixel(x_min_m_, y), to_pixel(x_max_m_, y), cv::Scalar(225, 225, 225), 1);
    if (labelled(y))
      cv::putText(img, cv::format("%.0f", y), to_pixel(x_min_m_, y) + cv::Point(-30, 5), cv::FONT_HERSHEY_SIMPLEX, 0.45,
                  cv::Scalar(90, 90, 90), 1, cv::LINE_AA);
  });
  const cv::Rect frame(to_pixel(x_min_m_, y_max_m_), to_pixel(x_max_m_, y_min_m_));
  cv::Mat inner = img(frame);
  const cv::Point offset = frame.tl();
  for (const Item& item : items_) {
    for (std::size_t i = 1; i < item.points.size(); ++i) {
      cv::line(inner, to_pixel(item.points[i - 1].x_m, item.points[i - 1].y_m) - offset,
               to_pixel(item.points[i].x_m, item.points[i].y_m) - offset, item.bgr, item.thickness_px, cv::LINE_AA);
    }
  }
  cv::rectangle(img, frame, cv::Scalar(0, 0, 0), 1);
  // Legend: one entry per distinct label, in order.
  int y = kMarginPx + 16;
  std::vector<std::string> seen;
  for (const Item& item : items_) {
    if (item.label.empty()) continue;
    bool dup = false;
    for (const std::string& l : seen) dup = dup || l == item.label;
    if (dup) continue;
    seen.push_back(item.label);
    const int x = width_px_ - kMarginPx - 190;
    cv::line(img, {x, y - 4}, {x + 25, y - 4}, item.bgr, std::max(2, item.thickness_px), cv::LINE_AA);
    cv::putText(img, item.label, {x + 32, y}, cv::FONT_HERSHEY_SIMPLEX, 0.45, cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
    y += 20;
  }
  if (!title_.empty())
    cv::putText(img, title_, {kMarginPx, 30}, cv::FONT_HERSHEY_SIMPLEX, 0.6, cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
  return img;
}

void PathPlot::save_png(const std::string& path) const {
  if (!cv::imwrite(path, render())) throw std::runtime_error("cannot write the plot '" + path + "'");
}

}  // namespace coopnav::telemetry

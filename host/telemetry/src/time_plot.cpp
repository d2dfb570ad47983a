#include "coopnav/telemetry/time_plot.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <utility>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

namespace coopnav::telemetry {

namespace {

constexpr int kLeftMarginPx = 95;    // tick labels and the rotated value label
constexpr int kRightMarginPx = 200;  // legend
constexpr int kTopMarginPx = 30;     // title
constexpr int kBottomMarginPx = 50;  // tick labels and the time label
constexpr double kFont = 0.45;
constexpr double kValuePadFraction = 0.03;  // of the value span, each side, before rounding to ticks
const cv::Scalar kInk(0, 0, 0);
const cv::Scalar kTickInk(70, 70, 70);
const cv::Scalar kGrid(228, 228, 228);

// Decimals that show every multiple of `step` exactly (step = m · 10^k, m ∈ {1, 2, 5}).
int decimals_for(double step) { return std::max(0, static_cast<int>(std::ceil(-std::log10(step) - 1e-9))); }

std::string tick_label(double v, const AxisTicks& ticks) {
  if (std::abs(v) < ticks.step * 1e-6) v = 0.0;  // no "-0"
  return cv::format("%.*f", decimals_for(ticks.step), v);
}

// Keeps far-off points drawable (cv::line clips, but needs int coordinates).
int to_int_px(double v) { return static_cast<int>(std::lround(std::clamp(v, -1.0e6, 1.0e6))); }

struct Axes {
  cv::Rect area;
  AxisTicks t, v;
};

cv::Point map_to_pixel(const Axes& a, double t_s, double value) {
  const double fx = (t_s - a.t.first) / (a.t.last() - a.t.first);
  const double fy = (value - a.v.first) / (a.v.last() - a.v.first);
  return {to_int_px(a.area.x + fx * (a.area.width - 1)), to_int_px(a.area.y + (1.0 - fy) * (a.area.height - 1))};
}

}  // namespace

AxisTicks nice_ticks(double lo, double hi, int target_count) {
  if (!std::isfinite(lo) || !std::isfinite(hi) || !(hi > lo))
    throw std::invalid_argument("nice_ticks: need finite lo < hi");
  const double raw = (hi - lo) / std::max(1, target_count);
  const double magnitude = std::pow(10.0, std::floor(std::log10(raw)));
  const double normalised = raw / magnitude;
  const double mantissa = normalised < 1.5 ? 1.0 : normalised < 3.0 ? 2.0 : normalised < 7.0 ? 5.0 : 10.0;
  AxisTicks ticks;
  ticks.step = mantissa * magnitude;
  const double first_index = std::floor(lo / ticks.step + 1e-9);
  const double last_index = std::ceil(hi / ticks.step - 1e-9);
  ticks.first = first_index * ticks.step;
  ticks.count = std::max(2, static_cast<int>(std::lround(last_index - first_index)) + 1);
  return ticks;
}

TimePlot::TimePlot(std::string y_label, int width_px, int height_px)
    : y_label_(std::move(y_label)), width_px_(width_px), height_px_(height_px) {
  if (width_px - kLeftMarginPx - kRightMarginPx < 50 || height_px - kTopMarginPx - kBottomMarginPx < 30)
    throw std::invalid_argument("TimePlot: canvas too small for the plot area");
}

void TimePlot::add_series(const std::string& label, std::vector<double> t_s, std::vector<double> values,
                          const cv::Scalar& bgr, int thickness_px) {
  if (t_s.size() != values.size())
    throw std::invalid_argument("TimePlot::add_series('" + label + "'): " + std::to_string(t_s.size()) + " times but " +
                                std::to_string(values.size()) + " values");
  series_.push_back({label, std::move(t_s), std::move(values), bgr, std::max(1, thickness_px)});
}

void TimePlot::set_time_range(double t_min_s, double t_max_s) {
  if (!std::isfinite(t_min_s) || !std::isfinite(t_max_s) || !(t_max_s > t_min_s))
    throw std::invalid_argument("TimePlot::set_time_range: need finite t_min_s < t_max_s");
  time_fixed_ = true;
  t_min_s_ = t_min_s;
  t_max_s_ = t_max_s;
}

cv::Rect TimePlot::plot_area() const {
  return {kLeftMarginPx, kTopMarginPx, width_px_ - kLeftMarginPx - kRightMarginPx,
          height_px_ - kTopMarginPx - kBottomMarginPx};
}

void TimePlot::time_range(double& lo, double& hi) const {
  if (time_fixed_) {
    lo = t_min_s_;
    hi = t_max_s_;
    return;
  }
  lo = std::numeric_limits<double>::infinity();
  hi = -lo;
  for (const Series& s : series_)
    for (const double t : s.t_s)
      if (std::isfinite(t)) {
        lo = std::min(lo, t);
        hi = std::max(hi, t);
      }
  if (!(lo <= hi)) {  // no data
    lo = 0.0;
    hi = 1.0;
  } else if (!(hi > lo)) {  // one instant
    lo -= 0.5;
    hi += 0.5;
  }
}

AxisTicks TimePlot::time_ticks() const {
  double lo = 0.0, hi = 1.0;
  time_range(lo, hi);
  return nice_ticks(lo, hi, 8);
}

AxisTicks TimePlot::value_ticks() const {
  double t_lo = 0.0, t_hi = 1.0;
  time_range(t_lo, t_hi);
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (const Series& s : series_)
    for (std::size_t i = 0; i < s.values.size(); ++i) {
      const double t = s.t_s[i], v = s.values[i];
      if (!std::isfinite(t) || !std::isfinite(v) || t < t_lo || t > t_hi) continue;
      lo = std::min(lo, v);
      hi = std::max(hi, v);
    }
  if (!(lo <= hi)) {
    lo = 0.0;
    hi = 1.0;
  }
  if (hi - lo <= 1e-9 * std::max(1.0, std::max(std::abs(lo), std::abs(hi)))) {  // flat: a band around it
    const double half = std::max(1e-3, 0.05 * std::abs(lo));
    lo -= half;
    hi += half;
  }
  const double pad = kValuePadFraction * (hi - lo);  // data never on the frame
  return nice_ticks(lo - pad, hi + pad, 5);
}

cv::Point TimePlot::to_pixel(double t_s, double value) const {
  return map_to_pixel(Axes{plot_area(), time_ticks(), value_ticks()}, t_s, value);
}

cv::Mat TimePlot::render() const {
  const Axes axes{plot_area(), time_ticks(), value_ticks()};
  const cv::Rect& area = axes.area;
  cv::Mat img(height_px_, width_px_, CV_8UC3, cv::Scalar(255, 255, 255));

  // Grid, tick marks and tick labels.
  for (int i = 0; i < axes.t.count; ++i) {
    const double t = axes.t.first + axes.t.step * i;
    const int x = map_to_pixel(axes, t, axes.v.first).x;
    cv::line(img, {x, area.y}, {x, area.y + area.height - 1}, kGrid, 1);
    cv::line(img, {x, area.y + area.height - 1}, {x, area.y + area.height + 4}, kInk, 1);
    const std::string label = tick_label(t, axes.t);
    int baseline = 0;
    const cv::Size size = cv::getTextSize(label, cv::FONT_HERSHEY_SIMPLEX, kFont, 1, &baseline);
    cv::putText(img, label, {x - size.width / 2, area.y + area.height + 8 + size.height}, cv::FONT_HERSHEY_SIMPLEX,
                kFont, kTickInk, 1, cv::LINE_AA);
  }
  for (int i = 0; i < axes.v.count; ++i) {
    const double v = axes.v.first + axes.v.step * i;
    const int y = map_to_pixel(axes, axes.t.first, v).y;
    cv::line(img, {area.x, y}, {area.x + area.width - 1, y}, kGrid, 1);
    cv::line(img, {area.x - 5, y}, {area.x, y}, kInk, 1);
    const std::string label = tick_label(v, axes.v);
    int baseline = 0;
    const cv::Size size = cv::getTextSize(label, cv::FONT_HERSHEY_SIMPLEX, kFont, 1, &baseline);
    cv::putText(img, label, {area.x - 9 - size.width, y + size.height / 2}, cv::FONT_HERSHEY_SIMPLEX, kFont, kTickInk,
                1, cv::LINE_AA);
  }

  // Series, clipped to the plot area; a NaN breaks the line.
  cv::Mat inner = img(area);
  const cv::Point offset = area.tl();
  for (const Series& s : series_) {
    bool have_previous = false;
    cv::Point previous;
    for (std::size_t i = 0; i < s.values.size(); ++i) {
      if (!std::isfinite(s.t_s[i]) || !std::isfinite(s.values[i])) {
        have_previous = false;
        continue;
      }
      const cv::Point p = map_to_pixel(axes, s.t_s[i], s.values[i]) - offset;
      if (have_previous) {
        cv::line(inner, previous, p, s.bgr, s.thickness_px, cv::LINE_AA);
      } else {
        cv::line(inner, p, p, s.bgr, s.thickness_px, cv::LINE_AA);  // an isolated sample stays visible
      }
      previous = p;
      have_previous = true;
    }
  }
  cv::rectangle(img, area, kInk, 1);

  // Legend right of the plot area: one entry per distinct label, in order.
  std::vector<std::string> seen;
  int legend_y = area.y + 14;
  for (const Series& s : series_) {
    if (s.label.empty() || std::find(seen.begin(), seen.end(), s.label) != seen.end()) continue;
    seen.push_back(s.label);
    const int x = area.x + area.width + 14;
    cv::line(img, {x, legend_y - 4}, {x + 25, legend_y - 4}, s.bgr, std::max(2, s.thickness_px), cv::LINE_AA);
    cv::putText(img, s.label, {x + 32, legend_y}, cv::FONT_HERSHEY_SIMPLEX, kFont, kInk, 1, cv::LINE_AA);
    legend_y += 20;
  }

  // Time label below the tick labels; value label rotated on the left; title above.
  {
    int baseline = 0;
    const cv::Size size = cv::getTextSize(time_label_, cv::FONT_HERSHEY_SIMPLEX, 0.5, 1, &baseline);
    cv::putText(img, time_label_, {area.x + area.width / 2 - size.width / 2, height_px_ - 8}, cv::FONT_HERSHEY_SIMPLEX,
                0.5, kInk, 1, cv::LINE_AA);
  }
  if (!y_label_.empty()) {
    int baseline = 0;
    const cv::Size size = cv::getTextSize(y_label_, cv::FONT_HERSHEY_SIMPLEX, 0.5, 1, &baseline);
    cv::Mat text(size.height + baseline + 4, size.width + 4, CV_8UC3, cv::Scalar(255, 255, 255));
    cv::putText(text, y_label_, {2, size.height + 2}, cv::FONT_HERSHEY_SIMPLEX, 0.5, kInk, 1, cv::LINE_AA);
    cv::Mat rotated;
    cv::rotate(text, rotated, cv::ROTATE_90_COUNTERCLOCKWISE);
    const int h = std::min(rotated.rows, area.height);
    const int y0 = area.y + (area.height - h) / 2;
    rotated(cv::Rect(0, (rotated.rows - h) / 2, rotated.cols, h)).copyTo(img(cv::Rect(6, y0, rotated.cols, h)));
  }
  if (!title_.empty()) cv::putText(img, title_, {area.x, 20}, cv::FONT_HERSHEY_SIMPLEX, 0.55, kInk, 1, cv::LINE_AA);
  return img;
}

void TimePlot::save_png(const std::string& path) const { write_png(path, render()); }

cv::Mat stack_panels(const std::vector<cv::Mat>& panels) {
  if (panels.empty()) throw std::invalid_argument("stack_panels: no panels");
  for (const cv::Mat& p : panels)
    if (p.cols != panels.front().cols || p.type() != panels.front().type())
      throw std::invalid_argument("stack_panels: panels differ in width or type");
  cv::Mat out;
  cv::vconcat(panels, out);
  return out;
}

void write_png(const std::string& path, const cv::Mat& image) {
  bool ok = false;
  try {
    ok = !image.empty() && cv::imwrite(path, image);
  } catch (const cv::Exception& e) {
    throw std::runtime_error("cannot write the PNG '" + path + "': " + e.what());
  }
  if (!ok) throw std::runtime_error("cannot write the PNG '" + path + "'");
}

}  // namespace coopnav::telemetry

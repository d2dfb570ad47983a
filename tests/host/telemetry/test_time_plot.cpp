#include <CppUTest/TestHarness.h>

#include <cmath>
#include <filesystem>
#include <limits>
#include <stdexcept>
#include <vector>

#include <unistd.h>

#include <opencv2/imgcodecs.hpp>

#include "coopnav/telemetry/time_plot.hpp"

using coopnav::telemetry::AxisTicks;
using coopnav::telemetry::nice_ticks;
using coopnav::telemetry::stack_panels;
using coopnav::telemetry::TimePlot;
using coopnav::telemetry::write_png;

namespace {

const cv::Scalar kRed(0, 0, 255);
const cv::Scalar kBlue(255, 0, 0);

std::vector<double> range_of_times(int n, double dt_s) {
  std::vector<double> t;
  for (int i = 0; i < n; ++i) t.push_back(i * dt_s);
  return t;
}

bool near_colour(const cv::Vec3b& px, const cv::Scalar& bgr, int tolerance = 40) {
  for (int c = 0; c < 3; ++c)
    if (std::abs(px[c] - static_cast<int>(bgr[c])) > tolerance) return false;
  return true;
}

int count_colour(const cv::Mat& img, const cv::Rect& region, const cv::Scalar& bgr) {
  int n = 0;
  for (int y = region.y; y < region.y + region.height; ++y)
    for (int x = region.x; x < region.x + region.width; ++x)
      n += img.at<cv::Vec3b>(y, x) ==
                   cv::Vec3b(static_cast<uchar>(bgr[0]), static_cast<uchar>(bgr[1]), static_cast<uchar>(bgr[2]))
               ? 1
               : 0;
  return n;
}

}  // namespace

TEST_GROUP(NiceTicks){};

TEST(NiceTicks, CoverTheRangeWithOneTwoOrFiveTimesAPowerOfTen) {
  const AxisTicks a = nice_ticks(0.03, 4.97, 5);
  DOUBLES_EQUAL(1.0, a.step, 1e-12);
  DOUBLES_EQUAL(0.0, a.first, 1e-12);
  DOUBLES_EQUAL(5.0, a.last(), 1e-12);
  LONGS_EQUAL(6, a.count);

  const AxisTicks b = nice_ticks(-0.0021, 0.0034, 5);  // thesis Fig. 4.19's scale
  DOUBLES_EQUAL(0.001, b.step, 1e-15);
  DOUBLES_EQUAL(-0.003, b.first, 1e-12);
  DOUBLES_EQUAL(0.004, b.last(), 1e-12);

  const AxisTicks c = nice_ticks(0.0, 340.0, 8);
  DOUBLES_EQUAL(50.0, c.step, 1e-12);
  DOUBLES_EQUAL(350.0, c.last(), 1e-9);

  const AxisTicks d = nice_ticks(88.2, 91.3, 5);
  DOUBLES_EQUAL(0.5, d.step, 1e-12);
  DOUBLES_EQUAL(88.0, d.first, 1e-12);
  DOUBLES_EQUAL(91.5, d.last(), 1e-12);
}

TEST(NiceTicks, RefuseAnEmptyOrNonFiniteRange) {
  CHECK_THROWS(std::invalid_argument, nice_ticks(1.0, 1.0));
  CHECK_THROWS(std::invalid_argument, nice_ticks(2.0, 1.0));
  CHECK_THROWS(std::invalid_argument, nice_ticks(0.0, std::numeric_limits<double>::infinity()));
}

TEST_GROUP(TimePlot){};

TEST(TimePlot, DrawsASeriesWhereItsValuesAre) {
  TimePlot p("y (m)", 800, 300);
  const std::vector<double> t = range_of_times(101, 0.1);  // 0 .. 10 s
  std::vector<double> ramp;
  for (const double ti : t) ramp.push_back(0.5 * ti);  // 0 .. 5 m
  p.add_series("ramp", t, ramp, kRed, 3);
  const cv::Mat img = p.render();
  LONGS_EQUAL(800, img.cols);
  LONGS_EQUAL(300, img.rows);
  CHECK(near_colour(img.at<cv::Vec3b>(p.to_pixel(4.0, 2.0)), kRed));
  CHECK(near_colour(img.at<cv::Vec3b>(p.to_pixel(8.0, 4.0)), kRed));
  const cv::Vec3b off_line = img.at<cv::Vec3b>(p.to_pixel(8.0, 1.0));
  CHECK(off_line[0] > 200 && off_line[1] > 200 && off_line[2] > 200);
  // Value axis widened to whole ticks around the data; time axis the data's span.
  CHECK(p.value_ticks().first <= 0.0 && p.value_ticks().last() >= 5.0);
  DOUBLES_EQUAL(0.0, p.time_ticks().first, 1e-12);
  DOUBLES_EQUAL(10.0, p.time_ticks().last(), 1e-12);
}

TEST(TimePlot, ANanValueBreaksTheLine) {
  TimePlot p("v", 800, 300);
  std::vector<double> t = range_of_times(11, 1.0), v(11, 1.0), slope;
  for (const double ti : t) slope.push_back(ti);
  v[4] = v[5] = v[6] = std::numeric_limits<double>::quiet_NaN();
  p.add_series("gappy", t, v, kRed, 3);
  p.add_series("slope", t, slope, kBlue, 1);
  const cv::Mat img = p.render();
  CHECK(near_colour(img.at<cv::Vec3b>(p.to_pixel(1.5, 1.0)), kRed));
  CHECK(near_colour(img.at<cv::Vec3b>(p.to_pixel(8.5, 1.0)), kRed));
  const cv::Vec3b in_gap = img.at<cv::Vec3b>(p.to_pixel(5.0, 1.0));
  CHECK_FALSE(near_colour(in_gap, kRed, 100));
}

TEST(TimePlot, AFlatSeriesGetsABandAroundItsValue) {
  TimePlot p("theta (deg)", 800, 300);
  p.add_series("flat", range_of_times(10, 1.0), std::vector<double>(10, 90.0), kRed, 2);
  const AxisTicks v = p.value_ticks();
  CHECK(v.first < 90.0 && v.last() > 90.0);
  CHECK(v.last() - v.first < 20.0);
  const cv::Mat img = p.render();
  CHECK(near_colour(img.at<cv::Vec3b>(p.to_pixel(4.5, 90.0)), kRed));
}

TEST(TimePlot, PanelsWithOneTimeRangeShareTheTimeAxis) {
  TimePlot a("x (m)", 900, 250), b("y (m)", 900, 250);
  a.add_series("a", range_of_times(50, 1.0), std::vector<double>(50, 1.0), kRed);
  b.add_series("b", range_of_times(20, 1.0), range_of_times(20, 3.0), kBlue);
  a.set_time_range(0.0, 49.0);
  b.set_time_range(0.0, 49.0);
  LONGS_EQUAL(a.to_pixel(0.0, 0.0).x, b.to_pixel(0.0, 0.0).x);
  LONGS_EQUAL(a.to_pixel(37.0, 0.0).x, b.to_pixel(37.0, 5.0).x);
  const cv::Mat stacked = stack_panels({a.render(), b.render()});
  LONGS_EQUAL(900, stacked.cols);
  LONGS_EQUAL(500, stacked.rows);
  TimePlot narrow("z", 700, 250);
  CHECK_THROWS(std::invalid_argument, stack_panels({a.render(), narrow.render()}));
  CHECK_THROWS(std::invalid_argument, stack_panels({}));
  CHECK_THROWS(std::invalid_argument, a.set_time_range(3.0, 3.0));
}

TEST(TimePlot, LegendListsLabelledSeriesOnly) {
  TimePlot p("v", 800, 300);
  const cv::Scalar kGreen(0, 255, 0);
  p.add_series("labelled", range_of_times(5, 1.0), {0, 1, 2, 3, 4}, kRed, 2);
  p.add_series("", range_of_times(5, 1.0), {4, 3, 2, 1, 0}, kGreen, 2);
  const cv::Mat img = p.render();
  const int right_of_plot = p.to_pixel(p.time_ticks().last(), 0.0).x + 2;
  const cv::Rect legend(right_of_plot, 0, img.cols - right_of_plot, img.rows);
  CHECK(count_colour(img, legend, kRed) > 10);
  LONGS_EQUAL(0, count_colour(img, legend, kGreen));
}

TEST(TimePlot, RefusesMismatchedSeriesAndTinyCanvases) {
  TimePlot p("v");
  CHECK_THROWS(std::invalid_argument, p.add_series("bad", {0.0, 1.0}, {1.0}, kRed));
  CHECK_THROWS(std::invalid_argument, TimePlot("v", 200, 300));
  CHECK_THROWS(std::invalid_argument, TimePlot("v", 800, 90));
}

TEST(TimePlot, SavesAReadablePngAndNamesAnUnwritablePath) {
  TimePlot p("v", 640, 240);
  p.add_series("s", range_of_times(3, 1.0), {0.0, 1.0, 0.5}, kRed);
  const std::string path =
      (std::filesystem::temp_directory_path() / ("coopnav_test_time_plot_" + std::to_string(::getpid()) + ".png"))
          .string();
  p.save_png(path);
  const cv::Mat back = cv::imread(path);
  LONGS_EQUAL(640, back.cols);
  LONGS_EQUAL(240, back.rows);
  std::filesystem::remove(path);
  try {
    write_png("/nonexistent-folder-coopnav/x.png", back);
    FAIL("write_png to a missing folder did not throw");
  } catch (const std::runtime_error& e) {
    CHECK(std::string(e.what()).find("/nonexistent-folder-coopnav/x.png") != std::string::npos);
  }
}

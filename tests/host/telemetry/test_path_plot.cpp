#include <CppUTest/TestHarness.h>

#include <cmath>
#include <cstdio>
#include <stdexcept>

#include <opencv2/imgcodecs.hpp>

#include "coopnav/telemetry/path_plot.hpp"

using coopnav::telemetry::PathPlot;

TEST_GROUP(PathPlot){};

TEST(PathPlot, MapsMetresToPixelsWithYUp) {
  PathPlot p(0.0, 4.0, 0.0, 2.0, 500);  // 100 px per metre inside a 50 px margin
  const cv::Point a = p.to_pixel(0.0, 0.0), b = p.to_pixel(4.0, 2.0);
  LONGS_EQUAL(50, a.x);
  LONGS_EQUAL(450, b.x);
  CHECK(b.y < a.y);  // y up
  LONGS_EQUAL(200, a.y - b.y);
}

TEST(PathPlot, DrawsLinesAndPathsWhereTheyAre) {
  PathPlot p(0.0, 4.0, 0.0, 4.0, 500);
  p.add_line(1.0, 0.0, cv::Scalar(255, 0, 0), 3, "x = 1");  // vertical line x = 1
  p.add_path({{2.0, 0.5}, {2.0, 3.5}}, cv::Scalar(0, 0, 255), 3, "path");
  const cv::Mat img = p.render();
  const cv::Vec3b on_line = img.at<cv::Vec3b>(p.to_pixel(1.0, 2.0));
  const cv::Vec3b on_path = img.at<cv::Vec3b>(p.to_pixel(2.0, 2.0));
  const cv::Vec3b empty = img.at<cv::Vec3b>(p.to_pixel(3.0, 2.2));
  CHECK(on_line[0] > 200 && on_line[2] < 60);
  CHECK(on_path[2] > 200 && on_path[0] < 60);
  CHECK(empty[0] > 200 && empty[1] > 200 && empty[2] > 200);
}

TEST(PathPlot, SavesAReadablePng) {
  PathPlot p(-1.0, 1.0, -1.0, 1.0, 300);
  p.add_path({{-0.5, -0.5}, {0.5, 0.5}}, cv::Scalar(0, 0, 0), 2, "diagonal");
  const std::string path = "/tmp/coopnav_test_path_plot.png";
  p.save_png(path);
  const cv::Mat back = cv::imread(path);
  LONGS_EQUAL(300, back.cols);
  std::remove(path.c_str());
}

// Bad extents end in an exception, never in a loop that does not end.
TEST(PathPlot, RefusesCoordinatesBeyondAHundredKilometresOrNotFinite) {
  CHECK_THROWS(std::invalid_argument, PathPlot(0.0, 1e308, 0.0, 1.0));
  CHECK_THROWS(std::invalid_argument, PathPlot(-1e6, 1.0, 0.0, 1.0));
  CHECK_THROWS(std::invalid_argument, PathPlot(0.0, NAN, 0.0, 1.0));
  CHECK_THROWS(std::invalid_argument, PathPlot(0.0, 1.0, 0.0, 1e4));  // 10 km tall on a 1 m wide plot
}

// A 90 km square still gets a grid of at most 40 lines per axis (0.5 m
// steps would be 180,000 lines): count the grid's gray columns on one row.
TEST(PathPlot, TheGridStaysBoundedForLargeExtents) {
  PathPlot p(0.0, 90'000.0, 0.0, 90'000.0, 800);
  const cv::Mat img = p.render();
  const int row = p.to_pixel(0.0, 46'234.0).y;  // between horizontal grid lines
  int grid_columns = 0;
  for (int x = 0; x < img.cols; ++x) {
    const cv::Vec3b c = img.at<cv::Vec3b>(row, x);
    if (c[0] == 225 && c[1] == 225 && c[2] == 225) ++grid_columns;
  }
  CHECK(grid_columns >= 5);
  CHECK(grid_columns <= 41);
  // Small extents keep the 0.5 m grid: 0, 0.5, ..., 4 m inside -0.2..4.2 m.
  PathPlot q(-0.2, 4.2, -0.2, 4.2, 500);
  const cv::Mat small = q.render();
  const int r = q.to_pixel(0.0, 1.25).y;
  int small_columns = 0;
  for (int x = 0; x < small.cols; ++x) {
    const cv::Vec3b c = small.at<cv::Vec3b>(r, x);
    if (c[0] == 225 && c[1] == 225 && c[2] == 225) ++small_columns;
  }
  LONGS_EQUAL(9, small_columns);
}

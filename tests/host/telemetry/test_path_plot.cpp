#include <CppUTest/TestHarness.h>

#include <cmath>
#include <cstdio>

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
  p.add_line(1.0, 0.0, cv::Scalar(255, 0, 0), 3, "x = 1");        // vertical line x = 1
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

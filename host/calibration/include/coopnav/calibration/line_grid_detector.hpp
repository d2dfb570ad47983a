// coopnav/calibration/line_grid_detector.hpp — the thesis's calibration
// pattern (§4.3, Fig. 4.2: 9 horizontal and 9 vertical dark lines on a light
// board, 81 intersections): the lines by the Hough transform, their
// intersections, each refined to sub-pixel precision (crossing_refiner.hpp).
//
// Steps: gray -> black-hat (closing minus image: thin dark lines light up,
// board edges and shading do not) -> Otsu threshold -> Hough lines
// (grid_lines.hpp) -> coarse intersections -> sub-pixel refinement.
// Points are returned row by row (pattern_points() order): columns left to
// right, rows top to bottom, as seen in the image, so the order is the same
// in every view that is not rotated by about 45 degrees or more in its plane.
//
// Not real-time code (allocates work images); a calibration tool.
// Time O(pixels * (kernel area + theta bins)).
#pragma once

#include <vector>

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include "coopnav/calibration/grid_lines.hpp"

namespace coopnav::calibration {

struct LineGridOptions {
  int max_line_width_px = 8;      // black-hat structuring element: a disc 2w + 1 wide
  double window_fraction = 0.35;  // refinement disc radius / nearest-neighbour distance
  double max_window_radius_px = 25.0;
  double min_window_radius_px = 3.0;
  GridLineOptions lines;
};

enum class LineGridStatus {
  kFound,
  kBadImage,         // empty, or not 8-bit gray / BGR
  kLinesNotFound,    // not cols + rows lines in two directions
  kCrossingOutside,  // an intersection (or its refinement disc) leaves the image
  kRefinementFailed  // an intersection could not be refined
};

const char* describe(LineGridStatus status) noexcept;

LineGridStatus detect_line_grid(const cv::Mat& image, int cols, int rows, const LineGridOptions& options,
                                std::vector<Eigen::Vector2d>& points_px);

}  // namespace coopnav::calibration

// coopnav/calibration/grid_lines.hpp — the two families of straight lines of
// the line-grid pattern (§4.3) from a binary image of its lines, by the Hough
// transform (§2.3; OpenCV's cv::HoughLines — not yet host/vision's HoughDetector,
// see docs/calibration.md): strongest lines first, duplicates
// of a line dropped, split into two directions, each family ordered across
// the image (columns left to right, rows top to bottom).
//
// Not real-time code (allocates); a calibration tool. Time: one Hough
// transform, O(foreground pixels * theta bins), plus O(candidates * lines).
#pragma once

#include <vector>

#include <Eigen/Core>
#include <opencv2/core.hpp>

namespace coopnav::calibration {

// A line n . p = rho_px with unit normal n = (cos theta, sin theta).
struct ImageLine {
  double rho_px = 0.0;
  double theta_rad = 0.0;
  double votes = 0.0;
  Eigen::Vector2d normal() const noexcept;
  Eigen::Vector2d direction() const noexcept;  // normal rotated by +90 degrees
};

struct GridLineOptions {
  double rho_step_px = 1.0;
  double theta_step_deg = 0.5;
  double min_votes_fraction = 0.5;     // of the strongest line's votes (a 2:1 length range)
  double duplicate_angle_deg = 8.0;    // lines closer in angle and ...
  double duplicate_distance_px = 4.0;  // ... in offset at the pattern centre are one line
  double merge_gap_fraction = 0.4;     // in a family, gaps below this times the median gap merge
};

enum class GridLinesStatus {
  kOk,
  kNoLines,         // the binary image has (almost) no line pixels
  kTooFewLines,     // a family has fewer lines than the pattern
  kFamiliesUnclear  // the lines do not form two distinct directions
};

struct GridLines {
  std::vector<ImageLine> columns;  // `cols` lines, left to right (normals point to +u)
  std::vector<ImageLine> rows;     // `rows` lines, top to bottom (normals point to +v)
};

// `binary`: CV_8UC1, line pixels non-zero. Finds `cols` column lines and `rows`
// row lines (which family is which: columns are the more vertical family).
GridLinesStatus find_grid_lines(const cv::Mat& binary, int cols, int rows, const GridLineOptions& options,
                                GridLines& out);

// Intersection of two lines; false when they are (nearly) parallel.
bool intersect(const ImageLine& a, const ImageLine& b, Eigen::Vector2d& p) noexcept;

}  // namespace coopnav::calibration

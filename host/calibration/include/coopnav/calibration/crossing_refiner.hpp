// coopnav/calibration/crossing_refiner.hpp — sub-pixel position of a crossing
// of two dark lines (one intersection of the line-grid pattern, §4.3).
//
// In a disc around the current estimate, each pixel's weight is its line
// strength (the black-hat image: how much darker it is than its
// surroundings). Pixels go to the nearer of the two current local lines; each
// line is refitted by weighted total least squares (weighted centroid and
// principal direction), the crossing is the two lines' intersection, and the
// disc is re-centred there, for a few iterations. The disc is small (a
// fraction of the grid spacing), so the lens distortion's curvature of the
// lines is negligible inside it.
//
// Not real-time code only because the grid detector is not; the call itself
// does not allocate and costs O(radius^2) per iteration.
#pragma once

#include <Eigen/Core>
#include <opencv2/core.hpp>

namespace coopnav::calibration {

struct CrossingEstimate {
  Eigen::Vector2d point_px;
  Eigen::Vector2d direction_a;  // unit directions of the two lines
  Eigen::Vector2d direction_b;
};

enum class CrossingStatus {
  kOk,
  kOutsideImage,     // the disc leaves the image
  kTooLittleSignal,  // a line has (almost) no weight in the disc
  kDiverged          // the estimate moved more than the disc radius
};

struct CrossingOptions {
  int iterations = 5;
  double weight_floor = 0.0;   // weights are max(0, strength - weight_floor)
  double converged_px = 1e-3;  // stop when the crossing moves less than this
};

// `strength`: CV_32FC1 line strength. Refines `estimate` in place.
CrossingStatus refine_crossing(const cv::Mat& strength, double radius_px, const CrossingOptions& options,
                               CrossingEstimate& estimate) noexcept;

}  // namespace coopnav::calibration

// coopnav/vision/line_refine.hpp — least-squares refinement of a Hough line on
// the binary image it came from: the set pixels within band_px of the line,
// their centroid and principal axis (total least squares) give the line's
// centre. A tile joint is several pixels wide and a Hough cell is 1 px x 1°,
// so the peak alone is off by up to half a cell; this recovers sub-pixel ρ and
// sub-degree θ.
//
// O(width * height) per line, no allocation, no exceptions: real-time safe.
#pragma once

#include <opencv2/core.hpp>

namespace coopnav::vision {

// Minimum number of set pixels in the band for a refinement; below it the
// Hough line is kept unchanged.
inline constexpr int kMinRefinePixels = 10;

// Refines (rho_px, theta_rad) in place (cv::HoughLines convention:
// x cos θ + y sin θ = ρ). `binary` is CV_8UC1, non-zero = set. Returns false
// (line unchanged) when fewer than kMinRefinePixels pixels lie in the band.
bool refine_line(const cv::Mat& binary, double band_px, double& rho_px, double& theta_rad) noexcept;

}  // namespace coopnav::vision

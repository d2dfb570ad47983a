// coopnav/calibration/chessboard_detector.hpp — chessboard inner corners by
// cv::findChessboardCorners, refined by cv::cornerSubPix.
//
// Not real-time code (OpenCV allocates); a calibration tool.
#pragma once

#include <vector>

#include <Eigen/Core>
#include <opencv2/core.hpp>

namespace coopnav::calibration {

inline constexpr int kMaxCornerSubPixHalfWindowPx = 11;

// `image`: CV_8UC1 or CV_8UC3. cols x rows inner corners. On success returns
// true and the corners row by row (index r * cols + c, pattern_points() order;
// rows run left to right in the image, as in detect_line_grid()),
// refined to sub-pixel precision with a search window of at most
// kMaxCornerSubPixHalfWindowPx, and at most 40 % of the smallest corner spacing.
bool detect_chessboard(const cv::Mat& image, int cols, int rows, std::vector<Eigen::Vector2d>& corners_px);

}  // namespace coopnav::calibration

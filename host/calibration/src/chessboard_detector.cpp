#include "coopnav/calibration/chessboard_detector.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

namespace coopnav::calibration {
namespace {

// Smallest distance between horizontally or vertically adjacent corners.
double smallest_spacing(const std::vector<cv::Point2f>& c, int cols, int rows) {
  double best = std::numeric_limits<double>::infinity();
  for (int r = 0; r < rows; ++r) {
    for (int k = 0; k < cols; ++k) {
      const cv::Point2f& p = c[static_cast<std::size_t>(r * cols + k)];
      if (k + 1 < cols) {
        best = std::min(best, static_cast<double>(cv::norm(p - c[static_cast<std::size_t>(r * cols + k + 1)])));
      }
      if (r + 1 < rows) {
        best = std::min(best, static_cast<double>(cv::norm(p - c[static_cast<std::size_t>((r + 1) * cols + k)])));
      }
    }
  }
  return best;
}

}  // namespace

bool detect_chessboard(const cv::Mat& image, int cols, int rows, std::vector<Eigen::Vector2d>& corners_px) {
  if (image.empty() || cols < 2 || rows < 2) return false;
  cv::Mat gray;
  if (image.channels() == 3) {
    cv::cvtColor(image, gray, cv::COLOR_BGR2GRAY);
  } else {
    gray = image;
  }
  std::vector<cv::Point2f> corners;
  const int flags = cv::CALIB_CB_ADAPTIVE_THRESH | cv::CALIB_CB_NORMALIZE_IMAGE;
  if (!cv::findChessboardCorners(gray, cv::Size(cols, rows), corners, flags)) return false;
  if (corners.size() != static_cast<std::size_t>(cols * rows)) return false;
  const int half =
      std::clamp(static_cast<int>(0.4 * smallest_spacing(corners, cols, rows)), 2, kMaxCornerSubPixHalfWindowPx);
  cv::cornerSubPix(gray, corners, cv::Size(half, half), cv::Size(-1, -1),
                   cv::TermCriteria(cv::TermCriteria::EPS + cv::TermCriteria::COUNT, 100, 1e-4));
  // OpenCV may start from either end of a board; the pattern is symmetric under
  // a half turn, so keep the order whose rows run left to right in the image
  // (as the line-grid detector does), which is the reversed list otherwise.
  if (corners[static_cast<std::size_t>(cols - 1)].x < corners[0].x) {
    std::reverse(corners.begin(), corners.end());
  }
  corners_px.clear();
  corners_px.reserve(corners.size());
  for (const cv::Point2f& p : corners) {
    corners_px.emplace_back(static_cast<double>(p.x), static_cast<double>(p.y));
  }
  return true;
}

}  // namespace coopnav::calibration

#include "coopnav/vision/floor_calibration.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

#include "coopnav/vision/homography.hpp"
#include "coopnav/vision/undistort_map.hpp"

namespace coopnav::vision {

std::vector<FloorPointPair> parse_point_pairs(std::istream& in, const std::string& source_name) {
  std::vector<FloorPointPair> pairs;
  std::string line;
  int line_number = 0;
  while (std::getline(in, line)) {
    ++line_number;
    if (const auto hash = line.find('#'); hash != std::string::npos) line.erase(hash);
    std::replace(line.begin(), line.end(), ',', ' ');
    std::istringstream fields(line);
    double v[4];
    int n = 0;
    std::string token;
    while (fields >> token) {
      if (n == 4) {
        throw std::runtime_error(source_name + ":" + std::to_string(line_number) +
                                 ": more than 4 numbers (expected \"u_px v_px x_m y_m\")");
      }
      std::size_t used = 0;
      try {
        v[n] = std::stod(token, &used);
      } catch (const std::exception&) {
        used = 0;
      }
      if (used != token.size() || !std::isfinite(v[n])) {
        throw std::runtime_error(source_name + ":" + std::to_string(line_number) + ": '" + token +
                                 "' is not a finite number (expected \"u_px v_px x_m y_m\")");
      }
      ++n;
    }
    if (n == 0) continue;
    if (n != 4) {
      throw std::runtime_error(source_name + ":" + std::to_string(line_number) + ": " + std::to_string(n) +
                               " numbers, expected 4 (\"u_px v_px x_m y_m\")");
    }
    pairs.push_back({{v[0], v[1]}, {v[2], v[3]}});
  }
  return pairs;
}

std::vector<FloorPointPair> chessboard_point_pairs(const cv::Mat& gray, const ChessboardOnFloor& board) {
  if (board.inner_cols < 2 || board.inner_rows < 2) {
    throw std::runtime_error("chessboard: need at least 2 x 2 inner corners (got " + std::to_string(board.inner_cols) +
                             " x " + std::to_string(board.inner_rows) + ")");
  }
  if (!(board.square_m > 0.0)) throw std::runtime_error("chessboard: square size must be > 0 m");
  if (gray.empty() || gray.type() != CV_8UC1) throw std::runtime_error("chessboard: need an 8-bit gray image");
  const cv::Size pattern(board.inner_cols, board.inner_rows);
  std::vector<cv::Point2f> corners;
  if (!cv::findChessboardCorners(gray, pattern, corners, cv::CALIB_CB_ADAPTIVE_THRESH | cv::CALIB_CB_NORMALIZE_IMAGE)) {
    throw std::runtime_error("chessboard: " + std::to_string(board.inner_cols) + " x " +
                             std::to_string(board.inner_rows) +
                             " inner corners not found in the image (check the pattern size, the "
                             "lighting and that the whole board is in view)");
  }
  cv::cornerSubPix(gray, corners, cv::Size(5, 5), cv::Size(-1, -1),
                   cv::TermCriteria(cv::TermCriteria::EPS + cv::TermCriteria::COUNT, 50, 1e-3));
  // A right-handed floor frame seen from above appears clockwise in the image
  // (v points down): the image cross product of the board's x step (along a
  // row) and y step (to the next row) is negative. OpenCV's order may be
  // mirrored; if so, reverse each row, leaving only the 180-degree ambiguity.
  const cv::Point2f step_x = corners[1] - corners[0];
  const cv::Point2f step_y = corners[static_cast<std::size_t>(board.inner_cols)] - corners[0];
  if (step_x.x * step_y.y - step_x.y * step_y.x > 0.0f) {
    for (int j = 0; j < board.inner_rows; ++j) {
      const auto row = corners.begin() + j * board.inner_cols;
      std::reverse(row, row + board.inner_cols);
    }
  }
  if (board.reverse_corner_order) std::reverse(corners.begin(), corners.end());
  const double c = std::cos(board.yaw_rad), s = std::sin(board.yaw_rad);
  std::vector<FloorPointPair> pairs;
  for (int j = 0; j < board.inner_rows; ++j) {
    for (int i = 0; i < board.inner_cols; ++i) {
      const cv::Point2f& p = corners[static_cast<std::size_t>(j * board.inner_cols + i)];
      const double bx = i * board.square_m, by = j * board.square_m;
      pairs.push_back({{static_cast<double>(p.x), static_cast<double>(p.y)},
                       {board.origin_x_m + c * bx - s * by, board.origin_y_m + s * bx + c * by}});
    }
  }
  return pairs;
}

void undistort_pair_pixels(std::vector<FloorPointPair>& pairs, const CameraIntrinsics& k) {
  if (!has_lens_distortion(k)) return;
  const CameraIntrinsics pinhole = pinhole_part(k);
  for (FloorPointPair& p : pairs) {
    Eigen::Vector2d uv;
    if (project(pinhole, unproject(k, p.image_px), uv)) p.image_px = uv;
  }
}

FloorCalibration calibrate_floor_homography(const std::vector<FloorPointPair>& pairs) {
  std::vector<Eigen::Vector2d> floor, image;
  for (const FloorPointPair& p : pairs) {
    floor.push_back(p.floor_m);
    image.push_back(p.image_px);
  }
  FloorCalibration out;
  switch (estimate_homography(floor, image, out.H_image_floor)) {
    case HomographyStatus::kOk: break;
    case HomographyStatus::kTooFewPoints:
      throw std::runtime_error("need at least 4 point pairs, got " + std::to_string(pairs.size()));
    case HomographyStatus::kNonFinite: throw std::runtime_error("a point pair has a NaN or infinite coordinate");
    case HomographyStatus::kDegenerate:
      throw std::runtime_error(
          "the point pairs do not determine a homography (collinear or coincident "
          "points?): use at least 4 points, no 3 of them on one line");
  }
  double sum_sq = 0.0;
  for (const FloorPointPair& p : pairs) {
    Eigen::Vector2d uv;
    if (!apply_homography(out.H_image_floor, p.floor_m, uv)) {
      throw std::runtime_error("a floor point maps to infinity through the fitted homography");
    }
    const double e = (uv - p.image_px).norm();
    sum_sq += e * e;
    out.max_px = std::max(out.max_px, e);
  }
  out.pairs = pairs.size();
  out.rms_px = std::sqrt(sum_sq / static_cast<double>(pairs.size()));
  return out;
}

}  // namespace coopnav::vision

// coopnav/vision/floor_calibration.hpp — off-line calibration of the floor
// camera's homography A (Eq. 3.28: s [u v 1]^T = A [x y 1]^T, a33 = 1 of
// footnote 7) from image <-> floor point pairs (thesis §3.4.2, Fig. 3.6),
// given directly or found on a chessboard lying on the floor at a known pose.
//
// NOT real-time code: start-up / tool use. Allocates, and throws
// std::runtime_error with a message a person can act on.
#pragma once

#include <cstddef>
#include <istream>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include "coopnav/common/camera_model.hpp"

namespace coopnav::vision {

struct FloorPointPair {
  Eigen::Vector2d image_px;  // (u = column, v = row)
  Eigen::Vector2d floor_m;   // (x, y) on the floor, robot frame M
};

// Point-pair file: one pair per line, "u_px v_px x_m y_m" separated by
// spaces, tabs or commas; '#' starts a comment; blank lines are ignored.
// Throws naming `source_name` and the line for a malformed line.
std::vector<FloorPointPair> parse_point_pairs(std::istream& in, const std::string& source_name);

// A chessboard on the floor: inner_cols x inner_rows inner corners (as
// cv::findChessboardCorners's pattern size), squares of square_m. Board frame:
// origin at the first corner OpenCV reports, x along the first row (inner_cols
// corners), y along the columns, right-handed on the floor (the corner order
// is mirrored when OpenCV's is not, judged from the camera being above the
// floor); its pose on the floor of M is (origin_x_m, origin_y_m, yaw_rad).
// OpenCV may still start at the diagonally opposite corner (a 180-degree
// turn): reverse_corner_order undoes that.
struct ChessboardOnFloor {
  int inner_cols = 0;
  int inner_rows = 0;
  double square_m = 0.0;
  double origin_x_m = 0.0;
  double origin_y_m = 0.0;
  double yaw_rad = 0.0;
  bool reverse_corner_order = false;  // OpenCV may start from the opposite corner
};

// Finds the board's inner corners in an 8-bit gray image (sub-pixel refined)
// and pairs each with its floor point. Throws when the board is not found or
// the description is invalid.
std::vector<FloorPointPair> chessboard_point_pairs(const cv::Mat& gray, const ChessboardOnFloor& board);

// Moves each pair's pixel from the camera's raw (distorted) frame to its
// pinhole part (pinhole_part in undistort_map.hpp: same fx, fy, cx, cy), the
// frame the floor pipeline's homography maps: K · undistort(K^-1 px)
// (coopnav::unproject, then project without distortion). No-op for a camera
// without distortion. O(pairs), start-up code.
void undistort_pair_pixels(std::vector<FloorPointPair>& pairs, const CameraIntrinsics& k);

struct FloorCalibration {
  Eigen::Matrix3d H_image_floor;  // A of Eq. 3.28 (floor -> image), a33 = 1
  double rms_px = 0.0;            // image reprojection error of the pairs through A
  double max_px = 0.0;
  std::size_t pairs = 0;
};

// DLT (estimate_homography) from the pairs. Throws when there are fewer than
// 4 pairs or they are degenerate (e.g. collinear).
FloorCalibration calibrate_floor_homography(const std::vector<FloorPointPair>& pairs);

}  // namespace coopnav::vision

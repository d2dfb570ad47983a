// coopnav/vision/floor_lines.hpp — from image lines to floor lines in the
// robot frame M (thesis §3.4.2), and the image <-> floor homography of a
// camera whose pose on the robot is known (Eq. 3.28).
//
// Frames: robot M: x forward, y left, z up, origin on the floor; floor points
// are (x, y, 0) in M. Image: pixel (u = column, v = row). A floor line in M is
// rho_m = x cos(alpha) + y sin(alpha) with rho_m >= 0 (Eq. 3.18).
//
// All calls: fixed-size Eigen, no allocation, no exceptions, constant time
// (per line), real-time safe.
#pragma once

#include <array>
#include <cstddef>

#include <Eigen/Geometry>

#include "coopnav/common/camera_model.hpp"
#include "coopnav/vision/hough.hpp"

namespace coopnav::vision {

// A line on the floor in the robot frame: rho_m = x cos(alpha_rad) + y sin(alpha_rad).
struct RobotFloorLine {
  double rho_m = 0.0;      // >= 0
  double alpha_rad = 0.0;  // (-pi, pi]
  int votes = 0;           // the Hough peak's votes (confidence)
};

struct RobotFloorLines {
  FixedVector<RobotFloorLine, kMaxLinesPerFrame> lines;
  std::size_t rejected = 0;  // image lines that could not be converted (see LineConversionStatus)
};

enum class LineConversionStatus {
  kOk,
  kOutsideImage,   // the (rho, theta) line does not cross the image
  kBeyondHorizon,  // an end point maps to infinity or behind the camera (homography sign flip)
  kDegenerate,     // the two floor points coincide
};

enum class FloorHomographyStatus {
  kOk,
  kBadIntrinsics,   // fx or fy not positive / not finite
  kFloorNotImaged,  // the camera centre is on the floor plane or the map is singular
  kA33Zero,         // the floor origin of M maps to infinity: a33 = 1 cannot be imposed
};

// Analytic homography A (Eq. 3.28, a33 = 1 as footnote 7) from the floor of
// the robot frame to the image: A ~ K [r1 r2 t] with [R | t] = T_camera_robot
// (= T_robot_camera^-1) and K from fx, fy, cx, cy, skew. Lens distortion is
// not part of a homography: A maps to undistorted pixels (exact when the
// camera has none). H_image_floor receives A; H_floor_image its inverse
// scaled to h33 = 1 (the image -> floor map the line conversion uses).
FloorHomographyStatus floor_homography_from_pose(const CameraIntrinsics& k, const Eigen::Isometry3d& T_robot_camera,
                                                 Eigen::Matrix3d& H_image_floor,
                                                 Eigen::Matrix3d& H_floor_image) noexcept;

// §3.4.2 for one line: (1) two points of the image line (the ends of its part
// inside the width_px x height_px image), (2) both to the floor of M by
// H_floor_image, (3) (rho_m, alpha) of the line through them. On kOk writes
// out.rho_m and out.alpha_rad (votes untouched); otherwise leaves out untouched.
LineConversionStatus image_line_to_robot_floor(const Eigen::Matrix3d& H_floor_image, double rho_px, double theta_rad,
                                               int width_px, int height_px, RobotFloorLine& out) noexcept;

// All lines of a frame (uses each line's refined rho_px / theta_rad); lines
// that fail are counted in out.rejected.
void image_lines_to_robot_floor(const Eigen::Matrix3d& H_floor_image, const HoughLines& image_lines, int width_px,
                                int height_px, RobotFloorLines& out) noexcept;

// The floor line through two floor points, in the canonical form above.
// Returns false when the points (nearly) coincide.
bool floor_line_through(const Eigen::Vector2d& a, const Eigen::Vector2d& b, RobotFloorLine& out) noexcept;

}  // namespace coopnav::vision

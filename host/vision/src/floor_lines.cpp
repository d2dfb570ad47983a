#include "coopnav/vision/floor_lines.hpp"

#include <cmath>

#include <Eigen/LU>

#include "coopnav/common/angles.hpp"
#include "coopnav/vision/homography.hpp"
#include "coopnav/vision/image_line.hpp"

namespace coopnav::vision {

FloorHomographyStatus floor_homography_from_pose(const CameraIntrinsics& k, const Eigen::Isometry3d& T_robot_camera,
                                                 Eigen::Matrix3d& H_image_floor,
                                                 Eigen::Matrix3d& H_floor_image) noexcept {
  if (!(k.fx > 0.0) || !(k.fy > 0.0) || !std::isfinite(k.fx) || !std::isfinite(k.fy)) {
    return FloorHomographyStatus::kBadIntrinsics;
  }
  Eigen::Matrix3d K;
  K << k.fx, k.skew, k.cx, 0.0, k.fy, k.cy, 0.0, 0.0, 1.0;
  const Eigen::Isometry3d T_camera_robot = T_robot_camera.inverse();
  // A floor point (x, y, 0) of M is x r1 + y r2 + t in the camera frame.
  Eigen::Matrix3d Rt;
  Rt.col(0) = T_camera_robot.linear().col(0);
  Rt.col(1) = T_camera_robot.linear().col(1);
  Rt.col(2) = T_camera_robot.translation();
  Eigen::Matrix3d A = K * Rt;  // Eq. 3.28
  const double scale = A.cwiseAbs().maxCoeff();
  if (!(std::abs(A.determinant()) > 1e-12 * scale * scale * scale)) return FloorHomographyStatus::kFloorNotImaged;
  if (!(std::abs(A(2, 2)) > 1e-12 * scale)) return FloorHomographyStatus::kA33Zero;
  A /= A(2, 2);  // footnote 7
  Eigen::Matrix3d A_inv = A.inverse();
  if (!(std::abs(A_inv(2, 2)) > 1e-12 * A_inv.cwiseAbs().maxCoeff())) return FloorHomographyStatus::kA33Zero;
  A_inv /= A_inv(2, 2);
  H_image_floor = A;
  H_floor_image = A_inv;
  return FloorHomographyStatus::kOk;
}

bool floor_line_through(const Eigen::Vector2d& a, const Eigen::Vector2d& b, RobotFloorLine& out) noexcept {
  const Eigen::Vector2d d = b - a;
  const double length = d.norm();
  if (!(length > 1e-9)) return false;
  Eigen::Vector2d n(-d.y() / length, d.x() / length);
  double rho = n.dot(a);  // Eq. 3.18
  if (rho < 0.0) {
    rho = -rho;
    n = -n;
  }
  out.rho_m = rho;
  out.alpha_rad = wrap_angle(std::atan2(n.y(), n.x()));
  return true;
}

LineConversionStatus image_line_to_robot_floor(const Eigen::Matrix3d& H_floor_image, double rho_px, double theta_rad,
                                               int width_px, int height_px, RobotFloorLine& out) noexcept {
  // Step 1: two points of the image line.
  Eigen::Vector2d p0, p1;
  if (!clip_line_to_image(rho_px, theta_rad, width_px, height_px, p0, p1)) {
    return LineConversionStatus::kOutsideImage;
  }
  // Step 2: to the floor. Both ends must lie on the same side of the horizon
  // (the homogeneous scale keeps its sign), or the segment crosses infinity.
  const Eigen::Vector3d q0 = H_floor_image * p0.homogeneous();
  const Eigen::Vector3d q1 = H_floor_image * p1.homogeneous();
  if (!(q0.z() * q1.z() > 0.0)) return LineConversionStatus::kBeyondHorizon;
  Eigen::Vector2d f0, f1;
  if (!apply_homography(H_floor_image, p0, f0) || !apply_homography(H_floor_image, p1, f1)) {
    return LineConversionStatus::kBeyondHorizon;
  }
  // Step 3: the floor line through them.
  RobotFloorLine line;
  if (!floor_line_through(f0, f1, line)) return LineConversionStatus::kDegenerate;
  out.rho_m = line.rho_m;
  out.alpha_rad = line.alpha_rad;
  return LineConversionStatus::kOk;
}

void image_lines_to_robot_floor(const Eigen::Matrix3d& H_floor_image, const HoughLines& image_lines, int width_px,
                                int height_px, RobotFloorLines& out) noexcept {
  out.lines.clear();
  out.rejected = 0;
  for (const HoughLine& l : image_lines.lines) {
    RobotFloorLine dst;
    if (image_line_to_robot_floor(H_floor_image, l.rho_px, l.theta_rad, width_px, height_px, dst) ==
        LineConversionStatus::kOk) {
      dst.votes = l.votes;
      out.lines.push_back(dst);  // never full: at most one per image line
    } else {
      ++out.rejected;
    }
  }
}

}  // namespace coopnav::vision

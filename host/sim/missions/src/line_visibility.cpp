#include "coopnav/sim/line_visibility.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>

#include "coopnav/vision/floor_lines.hpp"

namespace coopnav::sim {

double floor_camera_reach_m(const CameraIntrinsics& k, const Eigen::Isometry3d& T_robot_camera) {
  double reach_m = 0.0;
  for (const Eigen::Vector2d& uv :
       {Eigen::Vector2d(-0.5, -0.5), Eigen::Vector2d(k.width_px - 0.5, -0.5), Eigen::Vector2d(-0.5, k.height_px - 0.5),
        Eigen::Vector2d(k.width_px - 0.5, k.height_px - 0.5)}) {
    const Eigen::Vector3d d = T_robot_camera.linear() * unproject(k, uv);
    if (!(d.z() < -1e-6)) throw std::invalid_argument("camera_floor: an image corner looks above the horizon");
    const Eigen::Vector3d p = T_robot_camera.translation() - d * (T_robot_camera.translation().z() / d.z());
    reach_m = std::max(reach_m, p.head<2>().norm());
  }
  return reach_m;
}

LineVisibility::LineVisibility(const CameraIntrinsics& k, const Eigen::Isometry3d& T_robot_camera,
                               std::vector<FloorLine> lines, double min_length_px)
    : width_px_(k.width_px),
      height_px_(k.height_px),
      reach_m_(floor_camera_reach_m(k, T_robot_camera)),
      min_length_px_(min_length_px),
      lines_(std::move(lines)),
      seen_(lines_.size(), false) {
  Eigen::Matrix3d H_floor_image;
  if (vision::floor_homography_from_pose(k, T_robot_camera, H_image_floor_, H_floor_image) !=
      vision::FloorHomographyStatus::kOk) {
    throw std::invalid_argument("camera_floor: the mounting does not image the floor");
  }
  // The image centre's floor point is in front of the camera: its w gives the sign.
  const Eigen::Vector3d f = H_floor_image * Eigen::Vector3d(k.cx, k.cy, 1.0);
  const Eigen::Vector3d back = H_image_floor_ * (f / f.z());
  depth_sign_ = back.z() < 0.0 ? -1.0 : 1.0;
}

double LineVisibility::length_in_image_px(const coopnav::Pose2D& T, const FloorLine& l) const noexcept {
  // The line in the robot frame (Eq. 3.25 with this repository's frames).
  const double rho = l.rho_m - T.x_m * std::cos(l.alpha_rad) - T.y_m * std::sin(l.alpha_rad);
  const double alpha = l.alpha_rad - T.yaw_rad;
  if (std::abs(rho) > reach_m_) return 0.0;
  const Eigen::Vector2d foot(rho * std::cos(alpha), rho * std::sin(alpha));
  const Eigen::Vector2d dir(-std::sin(alpha), std::cos(alpha));
  constexpr double kStepM = 0.005;
  const int n = static_cast<int>(std::ceil(reach_m_ / kStepM));
  double length = 0.0;
  bool prev_in = false;
  Eigen::Vector2d prev;
  for (int i = -n; i <= n; ++i) {
    const Eigen::Vector2d p = foot + (i * kStepM) * dir;
    const Eigen::Vector3d q = H_image_floor_ * Eigen::Vector3d(p.x(), p.y(), 1.0);
    bool in = q.z() * depth_sign_ > 1e-12;
    Eigen::Vector2d uv;
    if (in) {
      uv = q.head<2>() / q.z();
      in = uv.x() >= -0.5 && uv.x() <= width_px_ - 0.5 && uv.y() >= -0.5 && uv.y() <= height_px_ - 0.5;
    }
    if (in && prev_in) length += (uv - prev).norm();
    prev_in = in;
    if (in) prev = uv;
  }
  return length;
}

void LineVisibility::add_pose(const coopnav::Pose2D& T) noexcept {
  for (std::size_t i = 0; i < lines_.size(); ++i) {
    if (!seen_[i] && length_in_image_px(T, lines_[i]) >= min_length_px_) seen_[i] = true;
  }
}

}  // namespace coopnav::sim

// The pan-tilt head's kinematics; see pan_tilt_mount.hpp.
#include "coopnav/pose/pan_tilt_mount.hpp"

namespace coopnav::pose {

Eigen::Isometry3d T_robot_pan_tilt(const PanTiltMount& mount, double pan_rad, double tilt_rad) noexcept {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = mount.pivot_robot_m;
  T.linear() =
      (Eigen::AngleAxisd(pan_rad, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(tilt_rad, Eigen::Vector3d::UnitY()))
          .toRotationMatrix();
  return T;
}

Eigen::Isometry3d T_pan_tilt_camera_forward(const Eigen::Vector3d& p_pan_tilt_camera_m) noexcept {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() << 0, 0, 1, -1, 0, 0, 0, -1, 0;
  T.translation() = p_pan_tilt_camera_m;
  return T;
}

}  // namespace coopnav::pose

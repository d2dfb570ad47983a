// Camera poses of the simulated robot; see camera_rig.hpp.
#include "coopnav/sim/camera_rig.hpp"

#include <cmath>

namespace coopnav::sim {

CameraIntrinsics marker_camera_intrinsics(const CameraMarkerSpec& spec) noexcept {
  CameraIntrinsics k;
  k.width_px = spec.width_px;
  k.height_px = spec.height_px;
  k.fx = k.fy = (spec.width_px / 2.0) / std::tan(spec.hfov_rad / 2.0);
  k.cx = (spec.width_px - 1) / 2.0;
  k.cy = (spec.height_px - 1) / 2.0;
  k.k1 = spec.k1;
  k.k2 = spec.k2;
  k.p1 = spec.p1;
  k.p2 = spec.p2;
  k.k3 = spec.k3;
  return k;
}

Eigen::Isometry3d T_robot_marker_camera(const PanTiltMount& mount, double pan_rad, double tilt_rad) noexcept {
  Eigen::Isometry3d T_robot_head = Eigen::Isometry3d::Identity();
  T_robot_head.translation() = Eigen::Vector3d(mount.x_m, mount.y_m, mount.z_m);
  T_robot_head.linear() =
      (Eigen::AngleAxisd(pan_rad, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(tilt_rad, Eigen::Vector3d::UnitY()))
          .toRotationMatrix();
  Eigen::Isometry3d T_head_camera = Eigen::Isometry3d::Identity();
  Eigen::Matrix3d R;
  // Columns: camera x (head right), camera y (head down), camera z (head forward).
  R.col(0) = Eigen::Vector3d(0.0, -1.0, 0.0);
  R.col(1) = Eigen::Vector3d(0.0, 0.0, -1.0);
  R.col(2) = Eigen::Vector3d(1.0, 0.0, 0.0);
  T_head_camera.linear() = R;
  T_head_camera.translation() = Eigen::Vector3d(mount.forward_m, 0.0, mount.up_m);
  return T_robot_head * T_head_camera;
}

}  // namespace coopnav::sim

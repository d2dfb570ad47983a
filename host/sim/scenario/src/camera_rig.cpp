// Camera poses of the simulated robot; see camera_rig.hpp.
#include "coopnav/sim/camera_rig.hpp"

#include <cmath>

#include "coopnav/pose/pan_tilt_mount.hpp"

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

Eigen::Isometry3d T_robot_marker_camera(const CameraMarkerSpec& spec, double pan_rad, double tilt_rad) noexcept {
  return pose::T_robot_pan_tilt(spec.pan_tilt, pan_rad, tilt_rad) *
         pose::T_pan_tilt_camera_forward(spec.p_pan_tilt_camera_m);
}

}  // namespace coopnav::sim

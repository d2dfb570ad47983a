// Camera poses of the simulated robot; see camera_rig.hpp.
#include "coopnav/sim/camera_rig.hpp"

#include <cmath>

#include "coopnav/pose/pan_tilt_mount.hpp"

#include "camera_section.hpp"

namespace coopnav::sim {

CameraIntrinsics marker_camera_intrinsics(const CameraMarkerSpec& spec) noexcept {
  return detail::centred_intrinsics(spec);
}

Eigen::Isometry3d T_robot_marker_camera(const CameraMarkerSpec& spec, double pan_rad, double tilt_rad) noexcept {
  return pose::T_robot_pan_tilt(spec.pan_tilt, pan_rad, tilt_rad) *
         pose::T_pan_tilt_camera_forward(spec.p_pan_tilt_camera_m);
}

}  // namespace coopnav::sim

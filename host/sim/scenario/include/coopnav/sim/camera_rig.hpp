// coopnav/sim/camera_rig.hpp — where the world simulator's two cameras are:
// the floor camera fixed on the robot (floor_camera.hpp's mount) and the
// marker camera on the pan-tilt head, whose pose follows the servos.
//
// Pan-tilt kinematics (the DBC's sign conventions: pan positive to the left,
// counter-clockwise seen from above; tilt positive downwards):
//   T_robot_head   = pose::T_robot_pan_tilt(pivot, pan, tilt) = Trans(pivot) · Rz(pan) · Ry(tilt)
//   T_head_camera  = pose::T_pan_tilt_camera_forward(camera centre in the head frame)
// Ry(+tilt) turns head x towards −z: the camera looks down. The host's pose
// chain (humanoid_pose.hpp) uses the same two functions.
//
// All calls O(1), noexcept, allocation free.
#pragma once

#include <Eigen/Geometry>

#include "coopnav/common/camera_model.hpp"
#include "coopnav/estimation/pose2d.hpp"
#include "coopnav/sim/world_spec.hpp"

namespace coopnav::sim {

// Centred pinhole from width, height and horizontal field of view (as
// floor_camera_intrinsics), plus the spec's lens distortion.
CameraIntrinsics marker_camera_intrinsics(const CameraMarkerSpec& spec) noexcept;

// Pose of the marker camera in the robot frame for the head at (pan, tilt).
Eigen::Isometry3d T_robot_marker_camera(const CameraMarkerSpec& spec, double pan_rad, double tilt_rad) noexcept;

}  // namespace coopnav::sim

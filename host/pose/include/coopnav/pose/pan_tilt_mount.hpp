// coopnav/pose/pan_tilt_mount.hpp — the pan-tilt head's kinematics, shared by
// the host's pose chain (humanoid_pose.hpp) and the simulator's camera rig.
// Sign conventions are the DBC's: pan positive to the left (counter-clockwise
// seen from above), tilt positive downwards.
//
// Plain values; every call O(1), noexcept, allocation free: real-time safe.
#pragma once

#include <Eigen/Geometry>

namespace coopnav::pose {

// Pan about the robot's z axis, then tilt about the panned y axis (positive
// tilt looks down), both axes through `pivot_robot_m`.
struct PanTiltMount {
  Eigen::Vector3d pivot_robot_m{0.0, 0.0, 0.30};
};
Eigen::Isometry3d T_robot_pan_tilt(const PanTiltMount& mount, double pan_rad, double tilt_rad) noexcept;

// A camera looking along the pan-tilt head's x axis (camera z = x, camera x =
// -y, camera y = -z), its centre at `p_pan_tilt_camera_m`: the nominal
// T_pan_tilt_camera before calibration.
Eigen::Isometry3d T_pan_tilt_camera_forward(const Eigen::Vector3d& p_pan_tilt_camera_m) noexcept;

}  // namespace coopnav::pose

// coopnav/common/pose2d.hpp — a planar pose (x, y, θ): the robot's, the
// humanoid's, a scenario's start; its composition, inverse and 3-D form.
// Plain values: no allocation, real-time safe, O(1).
#pragma once

#include <Eigen/Geometry>

namespace coopnav {

// T_frame_body as (x_m, y_m, yaw_rad), yaw counter-clockwise from the frame's +x axis.
struct Pose2D {
  double x_m = 0.0;
  double y_m = 0.0;
  double yaw_rad = 0.0;
};

// Composition a ⊕ b: pose b (given in the frame of a's body) expressed in a's frame.
Pose2D compose(const Pose2D& a, const Pose2D& b) noexcept;
// Inverse: the frame's origin seen from the body.
Pose2D inverse(const Pose2D& a) noexcept;
// The floor pose as a 3-D transform (z = 0, rotation about z).
Eigen::Isometry3d to_isometry(const Pose2D& p) noexcept;

}  // namespace coopnav

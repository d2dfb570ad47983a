// coopnav/estimation/pose2d.hpp — planar robot pose (x, y, θ) and a wheel
// odometry increment. Plain values: no allocation, real-time safe.
#pragma once

#include <cmath>

namespace coopnav::estimation {

// Pose of the robot in a planar frame: T_frame_robot as (x_m, y_m, yaw_rad),
// yaw counter-clockwise from the frame's +x axis.
struct Pose2D {
  double x_m = 0.0;
  double y_m = 0.0;
  double yaw_rad = 0.0;
};

// Encoder increments of one odometry period (the input u_t of Eq. 3.13):
// wheel rotation angles, positive = driving the robot forward.
struct WheelIncrement {
  double right_rad = 0.0;
  double left_rad = 0.0;
};

inline bool is_finite(const WheelIncrement& u) noexcept {
  return std::isfinite(u.right_rad) && std::isfinite(u.left_rad);
}

// Composition a ⊕ b: pose b (given in the frame of a's robot) expressed in a's frame.
Pose2D compose(const Pose2D& a, const Pose2D& b) noexcept;
// Inverse: the frame's origin seen from the robot.
Pose2D inverse(const Pose2D& a) noexcept;

}  // namespace coopnav::estimation

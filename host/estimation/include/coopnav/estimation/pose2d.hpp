// coopnav/estimation/pose2d.hpp — a wheel odometry increment (the pose itself
// is coopnav::Pose2D, common/pose2d.hpp). Plain values: no allocation,
// real-time safe.
#pragma once

#include <cmath>

#include "coopnav/common/pose2d.hpp"

namespace coopnav::estimation {

// Encoder increments of one odometry period (the input u_t of Eq. 3.13):
// wheel rotation angles, positive = driving the robot forward.
struct WheelIncrement {
  double right_rad = 0.0;
  double left_rad = 0.0;
};

inline bool is_finite(const WheelIncrement& u) noexcept {
  return std::isfinite(u.right_rad) && std::isfinite(u.left_rad);
}

}  // namespace coopnav::estimation

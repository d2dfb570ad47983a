// coopnav/common/angles.hpp — angle helpers. Header-only, constant time,
// no allocation, real-time safe.
#pragma once

#include <cmath>
#include <numbers>

namespace coopnav {

inline constexpr double kPi = std::numbers::pi;

// Wraps an angle to (-pi, pi].
inline double wrap_angle(double a_rad) noexcept {
  double r = std::remainder(a_rad, 2.0 * kPi);  // [-pi, pi]
  if (r <= -kPi) r += 2.0 * kPi;
  return r;
}

inline constexpr double deg_to_rad(double deg) noexcept { return deg * kPi / 180.0; }
inline constexpr double rad_to_deg(double rad) noexcept { return rad * 180.0 / kPi; }

}  // namespace coopnav

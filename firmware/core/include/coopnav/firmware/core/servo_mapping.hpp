// coopnav/firmware/core/servo_mapping.hpp — hobby-servo calibration: angle
// limits and the linear angle → pulse-width map through two measured points.
//
//   pulse(θ) = pulse_a + (θ - angle_a) · (pulse_b - pulse_a) / (angle_b - angle_a)
//
// with θ first clamped to [min_angle, max_angle]; every pulse the map can
// produce lies within the 1.0–2.0 ms hobby-servo range (checked by
// validate()). Trivially copyable, 32 bytes. All calls O(1), noexcept,
// allocation free and real-time safe.
#pragma once

#include <cstdint>

namespace coopnav::firmware {

inline constexpr std::uint32_t kServoPulseMinNs = 1'000'000;      // 1.0 ms
inline constexpr std::uint32_t kServoPulseMaxNs = 2'000'000;      // 2.0 ms
inline constexpr std::uint32_t kServoFramePeriodNs = 20'000'000;  // 50 Hz

struct ServoCalibration {
  float angle_a_rad = -1.5708F;  // first calibration point
  float pulse_a_ns = 1'000'000.0F;
  float angle_b_rad = 1.5708F;  // second calibration point
  float pulse_b_ns = 2'000'000.0F;
  float min_angle_rad = -1.5F;  // command limits
  float max_angle_rad = 1.5F;
  float max_slew_rad_s = 2.0F;  // slew-rate limit of the commanded angle
  float park_angle_rad = 0.0F;  // where "park" goes on command timeout
};

enum class ServoCalibrationStatus : std::uint8_t {
  kOk = 0,
  kNonFinite,
  kDegenerate,       // angle_a == angle_b
  kEmptyLimits,      // min_angle >= max_angle
  kPulseOutOfRange,  // pulse(min_angle) or pulse(max_angle) outside 1.0–2.0 ms
  kBadSlew,          // max_slew <= 0
  kParkOutsideLimits,
};

ServoCalibrationStatus validate(const ServoCalibration& calibration) noexcept;

// Clamps an angle to the calibration's limits; NaN maps to the park angle.
float clamp_angle(const ServoCalibration& calibration, float angle_rad) noexcept;

// Pulse width for an angle (clamped to the limits, then to 1.0–2.0 ms).
std::uint32_t angle_to_pulse_ns(const ServoCalibration& calibration, float angle_rad) noexcept;

}  // namespace coopnav::firmware

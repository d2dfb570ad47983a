// Servo calibration and pulse mapping; see servo_mapping.hpp.
#include "coopnav/firmware/core/servo_mapping.hpp"

#include <cmath>

namespace coopnav::firmware {
namespace {

float linear_pulse_ns(const ServoCalibration& c, float angle_rad) noexcept {
  return c.pulse_a_ns + (angle_rad - c.angle_a_rad) * (c.pulse_b_ns - c.pulse_a_ns) / (c.angle_b_rad - c.angle_a_rad);
}

bool pulse_in_range(float pulse_ns) noexcept {
  return pulse_ns >= static_cast<float>(kServoPulseMinNs) && pulse_ns <= static_cast<float>(kServoPulseMaxNs);
}

}  // namespace

ServoCalibrationStatus validate(const ServoCalibration& c) noexcept {
  const float fields[] = {c.angle_a_rad,   c.pulse_a_ns,    c.angle_b_rad,    c.pulse_b_ns,
                          c.min_angle_rad, c.max_angle_rad, c.max_slew_rad_s, c.park_angle_rad};
  for (const float field : fields) {
    if (!std::isfinite(field)) return ServoCalibrationStatus::kNonFinite;
  }
  if (c.angle_a_rad == c.angle_b_rad) return ServoCalibrationStatus::kDegenerate;
  if (!(c.min_angle_rad < c.max_angle_rad)) return ServoCalibrationStatus::kEmptyLimits;
  if (!pulse_in_range(linear_pulse_ns(c, c.min_angle_rad)) || !pulse_in_range(linear_pulse_ns(c, c.max_angle_rad))) {
    return ServoCalibrationStatus::kPulseOutOfRange;
  }
  if (!(c.max_slew_rad_s > 0.0F)) return ServoCalibrationStatus::kBadSlew;
  if (c.park_angle_rad < c.min_angle_rad || c.park_angle_rad > c.max_angle_rad) {
    return ServoCalibrationStatus::kParkOutsideLimits;
  }
  return ServoCalibrationStatus::kOk;
}

float clamp_angle(const ServoCalibration& c, float angle_rad) noexcept {
  if (std::isnan(angle_rad)) return c.park_angle_rad;
  if (angle_rad < c.min_angle_rad) return c.min_angle_rad;
  if (angle_rad > c.max_angle_rad) return c.max_angle_rad;
  return angle_rad;
}

std::uint32_t angle_to_pulse_ns(const ServoCalibration& c, float angle_rad) noexcept {
  float pulse_ns = linear_pulse_ns(c, clamp_angle(c, angle_rad));
  if (!(pulse_ns >= static_cast<float>(kServoPulseMinNs))) pulse_ns = static_cast<float>(kServoPulseMinNs);
  if (pulse_ns > static_cast<float>(kServoPulseMaxNs)) pulse_ns = static_cast<float>(kServoPulseMaxNs);
  return static_cast<std::uint32_t>(std::lround(pulse_ns));
}

}  // namespace coopnav::firmware

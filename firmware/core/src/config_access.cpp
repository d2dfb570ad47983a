// Board configuration over CAN: each board's parameter table; the rest is
// config_access.hpp.
#include "coopnav/firmware/core/config_access.hpp"

namespace coopnav::firmware {
namespace {

bool whole(float value, float lo, float hi) noexcept {
  return std::isfinite(value) && value >= lo && value <= hi && value == std::floor(value);
}

}  // namespace

template <>
ConfigAccessStatus BoardConfigAccess<WheelConfig>::read_key(const WheelConfig& pending, std::uint8_t key,
                                                            float& value) noexcept {
  switch (key) {
    case boot::kKeyWheelKp: value = pending.kp_duty_per_rad_s; break;
    case boot::kKeyWheelKi: value = pending.ki_duty_per_rad; break;
    case boot::kKeyWheelMaxAccel: value = pending.max_accel_rad_s2; break;
    case boot::kKeyWheelDutyLimit: value = pending.duty_limit; break;
    case boot::kKeyWheelMaxVelocity: value = pending.max_velocity_rad_s; break;
    case boot::kKeyWheelCommandTimeout: value = static_cast<float>(pending.command_timeout_ms); break;
    case boot::kKeyWheelNodeId: value = static_cast<float>(pending.node_id); break;
    default: return ConfigAccessStatus::kUnknownKey;
  }
  return ConfigAccessStatus::kOk;
}

template <>
ConfigAccessStatus BoardConfigAccess<WheelConfig>::write_key(WheelConfig& next, std::uint8_t key,
                                                             float value) noexcept {
  switch (key) {
    case boot::kKeyWheelKp: next.kp_duty_per_rad_s = value; break;
    case boot::kKeyWheelKi: next.ki_duty_per_rad = value; break;
    case boot::kKeyWheelMaxAccel: next.max_accel_rad_s2 = value; break;
    case boot::kKeyWheelDutyLimit: next.duty_limit = value; break;
    case boot::kKeyWheelMaxVelocity: next.max_velocity_rad_s = value; break;
    case boot::kKeyWheelCommandTimeout:
      if (!whole(value, 1.0F, 65535.0F)) return ConfigAccessStatus::kBadValue;
      next.command_timeout_ms = static_cast<std::uint16_t>(value);
      break;
    case boot::kKeyWheelNodeId:
      if (!whole(value, 1.0F, 2.0F)) return ConfigAccessStatus::kBadValue;
      next.node_id = static_cast<std::uint8_t>(value);
      break;
    default: return ConfigAccessStatus::kUnknownKey;
  }
  return ConfigAccessStatus::kOk;
}

template <>
ConfigAccessStatus BoardConfigAccess<PanTiltConfig>::read_key(const PanTiltConfig& pending, std::uint8_t key,
                                                              float& value) noexcept {
  const ServoCalibration& pan = pending.servo[PanTiltConfig::kPan];
  const ServoCalibration& tilt = pending.servo[PanTiltConfig::kTilt];
  switch (key) {
    case boot::kKeyPanMin: value = pan.min_angle_rad; break;
    case boot::kKeyPanMax: value = pan.max_angle_rad; break;
    case boot::kKeyTiltMin: value = tilt.min_angle_rad; break;
    case boot::kKeyTiltMax: value = tilt.max_angle_rad; break;
    case boot::kKeyPanSlew: value = pan.max_slew_rad_s; break;
    case boot::kKeyTiltSlew: value = tilt.max_slew_rad_s; break;
    case boot::kKeyPanTiltCommandTimeout: value = static_cast<float>(pending.command_timeout_ms); break;
    default: return ConfigAccessStatus::kUnknownKey;
  }
  return ConfigAccessStatus::kOk;
}

template <>
ConfigAccessStatus BoardConfigAccess<PanTiltConfig>::write_key(PanTiltConfig& next, std::uint8_t key,
                                                               float value) noexcept {
  ServoCalibration& pan = next.servo[PanTiltConfig::kPan];
  ServoCalibration& tilt = next.servo[PanTiltConfig::kTilt];
  switch (key) {
    case boot::kKeyPanMin: pan.min_angle_rad = value; break;
    case boot::kKeyPanMax: pan.max_angle_rad = value; break;
    case boot::kKeyTiltMin: tilt.min_angle_rad = value; break;
    case boot::kKeyTiltMax: tilt.max_angle_rad = value; break;
    case boot::kKeyPanSlew: pan.max_slew_rad_s = value; break;
    case boot::kKeyTiltSlew: tilt.max_slew_rad_s = value; break;
    case boot::kKeyPanTiltCommandTimeout:
      if (!whole(value, 1.0F, 65535.0F)) return ConfigAccessStatus::kBadValue;
      next.command_timeout_ms = static_cast<std::uint16_t>(value);
      break;
    default: return ConfigAccessStatus::kUnknownKey;
  }
  return ConfigAccessStatus::kOk;
}

}  // namespace coopnav::firmware

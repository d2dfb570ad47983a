// Board configuration over CAN; see config_access.hpp.
#include "coopnav/firmware/core/config_access.hpp"

namespace coopnav::firmware {
namespace {

bool whole(float value, float lo, float hi) noexcept {
  return std::isfinite(value) && value >= lo && value <= hi && value == std::floor(value);
}

ConfigAccessStatus io(hal::ConfigStoreStatus status) noexcept {
  return status == hal::ConfigStoreStatus::kOk ? ConfigAccessStatus::kOk : ConfigAccessStatus::kIoError;
}

}  // namespace

ConfigAccessStatus WheelConfigAccess::do_get(const void* self, std::uint8_t key, float& value) noexcept {
  const auto& pending = static_cast<const WheelConfigAccess*>(self)->pending_;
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

ConfigAccessStatus WheelConfigAccess::do_set(void* self, std::uint8_t key, float value) noexcept {
  auto& pending = static_cast<WheelConfigAccess*>(self)->pending_;
  WheelConfig next = pending;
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
  if (validate(next) != WheelConfigStatus::kOk) return ConfigAccessStatus::kBadValue;
  pending = next;
  return ConfigAccessStatus::kOk;
}

ConfigAccessStatus WheelConfigAccess::do_save(void* self) noexcept {
  auto* access = static_cast<WheelConfigAccess*>(self);
  return io(save_config(access->store_, kWheelConfigMagic, access->pending_));
}

void WheelConfigAccess::do_defaults(void* self) noexcept {
  static_cast<WheelConfigAccess*>(self)->pending_ = WheelConfig{};
}

ConfigAccessStatus PanTiltConfigAccess::do_get(const void* self, std::uint8_t key, float& value) noexcept {
  const auto& pending = static_cast<const PanTiltConfigAccess*>(self)->pending_;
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

ConfigAccessStatus PanTiltConfigAccess::do_set(void* self, std::uint8_t key, float value) noexcept {
  auto& pending = static_cast<PanTiltConfigAccess*>(self)->pending_;
  PanTiltConfig next = pending;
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
  if (validate(next) != PanTiltConfigStatus::kOk) return ConfigAccessStatus::kBadValue;
  pending = next;
  return ConfigAccessStatus::kOk;
}

ConfigAccessStatus PanTiltConfigAccess::do_save(void* self) noexcept {
  auto* access = static_cast<PanTiltConfigAccess*>(self);
  return io(save_config(access->store_, kPanTiltConfigMagic, access->pending_));
}

void PanTiltConfigAccess::do_defaults(void* self) noexcept {
  static_cast<PanTiltConfigAccess*>(self)->pending_ = PanTiltConfig{};
}

}  // namespace coopnav::firmware

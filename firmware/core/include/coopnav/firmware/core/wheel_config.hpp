// coopnav/firmware/core/wheel_config.hpp — the wheel board's configuration
// (stored in non-volatile memory, see config_record.hpp) and its validation.
//
// Trivially copyable, 60 bytes. validate() is O(1), noexcept, real-time safe.
#pragma once

#include <cstdint>

namespace coopnav::firmware {

enum class TimeoutAction : std::uint8_t {
  kRampToZero = 0,  // decelerate the setpoint to 0 at max_accel_rad_s2, PI keeps control
  kBrake = 1,       // short the motor (dynamic brake) at once
};

struct WheelConfig {
  std::uint8_t node_id = 1;  // 1 = left, 2 = right
  TimeoutAction timeout_action = TimeoutAction::kRampToZero;
  std::uint16_t command_timeout_ms = 100;
  float kp_duty_per_rad_s = 0.125F;         // PI proportional gain
  float ki_duty_per_rad = 2.5F;             // PI integral gain (duty per rad/s per s)
  float duty_limit = 1.0F;                  // |duty| saturation, (0, 1]
  float max_velocity_rad_s = 30.0F;         // setpoint clamp, (0, 30] (the DBC range)
  float max_accel_rad_s2 = 200.0F;          // setpoint acceleration limit, > 0
  float counts_per_rev = 2048.0F;           // encoder counts per wheel revolution (x4)
  std::uint16_t velocity_window_ticks = 8;  // velocity estimator window N (delay N/2 ms)
  std::uint16_t stall_time_ms = 300;        // encoder-stall detection time
  float stall_duty = 0.6F;                  // |duty| at or above which a stall is watched for
  std::uint32_t stall_counts = 2;           // at most this much travel over stall_time_ms = stall
};

enum class WheelConfigStatus : std::uint8_t {
  kOk = 0,
  kBadNodeId,
  kBadGains,  // not finite or negative
  kBadDutyLimit,
  kBadVelocityLimit,
  kBadAccelLimit,
  kBadEncoder,  // counts_per_rev or window out of range
  kBadTimeout,  // command_timeout_ms == 0
  kBadStallDetection,
  kBadTimeoutAction,
};

WheelConfigStatus validate(const WheelConfig& config) noexcept;

}  // namespace coopnav::firmware

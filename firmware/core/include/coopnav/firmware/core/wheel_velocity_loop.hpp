// coopnav/firmware/core/wheel_velocity_loop.hpp — the wheel's velocity loop:
// setpoint acceleration limit followed by the PI controller (thesis §1.4.1:
// PI velocity control embedded in the wheel board, fed by the encoder).
//
//   r[k] = ramp(target, max_accel · T)          setpoint acceleration limit
//   u[k] = PI(r[k], v[k]) in [-duty_limit, duty_limit], clamping anti-windup
//
// Memory: 48 bytes, no heap. step()/reset() O(1), noexcept, real-time safe.
#pragma once

#include "coopnav/firmware/core/wheel_config.hpp"
#include "coopnav/shared/pi_controller.hpp"
#include "coopnav/shared/rate_limiter.hpp"

namespace coopnav::firmware {

class WheelVelocityLoop {
 public:
  static constexpr float kPeriodS = 0.001F;  // the 1 kHz control tick

  // Takes gains, limits and the acceleration limit from a validated config.
  // Returns false when the PI or the ramp refuse their part.
  bool configure(const WheelConfig& config) noexcept;

  // Starts from rest at the measured velocity: integral 0, ramp at `measured`.
  void reset(float measured_rad_s) noexcept;

  // One control period: returns the duty to apply.
  float step(float target_rad_s, float measured_rad_s) noexcept;

  float setpoint_rad_s() const noexcept { return ramp_.value(); }
  const PiController& pi() const noexcept { return pi_; }

 private:
  PiController pi_;
  RateLimiter ramp_;
  float max_velocity_rad_s_ = 0.0F;
};

// Encoder-stall fault: |duty| >= stall_duty for stall_time_ms while the wheel
// moved no more than stall_counts. Memory: 32 bytes. O(1), real-time safe.
class StallDetector {
 public:
  void configure(const WheelConfig& config) noexcept;
  void reset() noexcept { watching_ = false; }
  // One tick; returns true when a stall is detected (the caller latches it).
  bool update(float duty, std::int64_t position_counts) noexcept;

 private:
  float stall_duty_ = 1.0F;
  std::uint32_t stall_ticks_ = 1;
  std::uint32_t stall_counts_ = 0;
  std::uint32_t watched_ticks_ = 0;
  std::int64_t start_counts_ = 0;
  bool watching_ = false;
};

}  // namespace coopnav::firmware

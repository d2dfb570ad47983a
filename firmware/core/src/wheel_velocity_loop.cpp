// Wheel velocity loop and stall detection; see wheel_velocity_loop.hpp.
#include "coopnav/firmware/core/wheel_velocity_loop.hpp"

#include <cmath>

namespace coopnav::firmware {

bool WheelVelocityLoop::configure(const WheelConfig& config) noexcept {
  PiConfig pi;
  pi.kp = config.kp_duty_per_rad_s;
  pi.ki_per_s = config.ki_duty_per_rad;
  pi.output_min = -config.duty_limit;
  pi.output_max = config.duty_limit;
  pi.period_s = kPeriodS;
  if (pi_.configure(pi) != PiConfigStatus::kOk) return false;
  if (!ramp_.configure(config.max_accel_rad_s2, kPeriodS)) return false;
  max_velocity_rad_s_ = config.max_velocity_rad_s;
  reset(0.0F);
  return true;
}

void WheelVelocityLoop::reset(float measured_rad_s) noexcept {
  pi_.reset();
  ramp_.reset(std::isfinite(measured_rad_s) ? measured_rad_s : 0.0F);
}

float WheelVelocityLoop::step(float target_rad_s, float measured_rad_s) noexcept {
  float target = target_rad_s;
  if (target > max_velocity_rad_s_) target = max_velocity_rad_s_;
  if (target < -max_velocity_rad_s_) target = -max_velocity_rad_s_;
  const float setpoint = ramp_.step(target);
  return pi_.update(setpoint, measured_rad_s);
}

void StallDetector::configure(const WheelConfig& config) noexcept {
  stall_duty_ = config.stall_duty;
  stall_ticks_ = config.stall_time_ms;  // one tick per millisecond
  stall_counts_ = config.stall_counts;
  watching_ = false;
}

bool StallDetector::update(float duty, std::int64_t position_counts) noexcept {
  if (!(std::fabs(duty) >= stall_duty_)) {
    watching_ = false;
    return false;
  }
  if (!watching_) {
    watching_ = true;
    watched_ticks_ = 0;
    start_counts_ = position_counts;
    return false;
  }
  const std::int64_t travel = position_counts - start_counts_;
  if (travel > static_cast<std::int64_t>(stall_counts_) || -travel > static_cast<std::int64_t>(stall_counts_)) {
    // Moving: restart the window here.
    watched_ticks_ = 0;
    start_counts_ = position_counts;
    return false;
  }
  ++watched_ticks_;
  return watched_ticks_ >= stall_ticks_;
}

}  // namespace coopnav::firmware

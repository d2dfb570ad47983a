// coopnav/shared/rate_limiter.hpp — slew-rate limiter: moves a value toward a
// target by at most max_rate * period per step.
//
// Used for the wheel setpoint acceleration limit (rad/s²) and the servo slew
// limit (rad/s). Memory: 12 bytes, no heap. step()/reset() are O(1),
// noexcept and real-time safe.
#pragma once

namespace coopnav {

class RateLimiter {
 public:
  // max_rate_per_s > 0 and period_s > 0, both finite; returns false (and
  // keeps the previous setting) otherwise. Configuration time.
  bool configure(float max_rate_per_s, float period_s) noexcept;

  // One period: returns the new value, at most max_step() away from the last.
  // A non-finite target leaves the value unchanged.
  float step(float target) noexcept;

  // Jumps to `value` (e.g. the measured state when a controller is enabled).
  void reset(float value) noexcept { value_ = value; }

  float value() const noexcept { return value_; }
  float max_step() const noexcept { return max_step_; }
  // True when the last step() was limited (the target was not reached).
  bool limiting() const noexcept { return limiting_; }

 private:
  float max_step_ = 0.0F;
  float value_ = 0.0F;
  bool limiting_ = false;
};

}  // namespace coopnav

// Slew-rate limiter; see rate_limiter.hpp.
#include "coopnav/shared/rate_limiter.hpp"

#include <cmath>

namespace coopnav {

bool RateLimiter::configure(float max_rate_per_s, float period_s) noexcept {
  if (!std::isfinite(max_rate_per_s) || !std::isfinite(period_s) || !(max_rate_per_s > 0.0F) || !(period_s > 0.0F)) {
    return false;
  }
  max_step_ = max_rate_per_s * period_s;
  return true;
}

float RateLimiter::step(float target) noexcept {
  if (!std::isfinite(target)) {
    limiting_ = false;
    return value_;
  }
  const float delta = target - value_;
  if (delta > max_step_) {
    value_ += max_step_;
    limiting_ = true;
  } else if (delta < -max_step_) {
    value_ -= max_step_;
    limiting_ = true;
  } else {
    value_ = target;
    limiting_ = false;
  }
  return value_;
}

}  // namespace coopnav

// Moving-window velocity estimate; see velocity_estimator.hpp.
#include "coopnav/firmware/core/velocity_estimator.hpp"

#include <cmath>
#include <numbers>

namespace coopnav::firmware {

bool VelocityEstimator::configure(std::size_t window, float counts_per_rev, float period_s,
                                  std::int64_t position_counts) noexcept {
  if (window < 1 || window > kMaxWindow || !std::isfinite(counts_per_rev) || !(counts_per_rev > 0.0F) ||
      !std::isfinite(period_s) || !(period_s > 0.0F)) {
    return false;
  }
  window_ = window;
  rad_per_count_ = 2.0F * std::numbers::pi_v<float> / counts_per_rev;
  period_s_ = period_s;
  head_ = 0;
  filled_ = 1;
  history_[0] = position_counts;
  velocity_rad_s_ = 0.0F;
  return true;
}

float VelocityEstimator::update(std::int64_t position_counts) noexcept {
  constexpr std::size_t kSlots = kMaxWindow + 1;
  head_ = (head_ + 1) % kSlots;
  history_[head_] = position_counts;
  if (filled_ < window_ + 1) ++filled_;
  const std::size_t span = filled_ - 1;  // periods between oldest and newest
  const std::size_t oldest = (head_ + kSlots - span) % kSlots;
  const auto counts = static_cast<float>(position_counts - history_[oldest]);
  velocity_rad_s_ = counts * rad_per_count_ / (static_cast<float>(span) * period_s_);
  return velocity_rad_s_;
}

float VelocityEstimator::delay_s() const noexcept { return 0.5F * static_cast<float>(window_) * period_s_; }

}  // namespace coopnav::firmware

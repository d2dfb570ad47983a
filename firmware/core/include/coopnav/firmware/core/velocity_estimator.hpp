// coopnav/firmware/core/velocity_estimator.hpp — wheel velocity from encoder
// positions by a moving-window difference (an N-tap moving average of the
// per-tick velocity).
//
//   v[k] = (p[k] - p[k-N]) / (N · T) · 2π / counts_per_rev
//
// Delay: the estimate is the mean velocity over the last N periods, so its
// group delay is N·T/2 (N = 8 at 1 kHz: 4 ms). Resolution: 2π/(cpr·N·T) rad/s
// (2048 cpr, N = 8: 0.38 rad/s). Memory: 8·kMaxWindow + 16 bytes inline, no
// heap. update() is O(1), noexcept, real-time safe.
#pragma once

#include <cstddef>
#include <cstdint>

namespace coopnav::firmware {

class VelocityEstimator {
 public:
  static constexpr std::size_t kMaxWindow = 64;  // taps

  // window in [1, kMaxWindow], counts_per_rev > 0, period_s > 0; returns false
  // (unchanged) otherwise. Resets the history to `position_counts`.
  bool configure(std::size_t window, float counts_per_rev, float period_s, std::int64_t position_counts) noexcept;

  // One period: the new 64-bit position; returns the velocity in rad/s. Until
  // N samples exist, the difference spans the samples available.
  float update(std::int64_t position_counts) noexcept;

  float velocity_rad_s() const noexcept { return velocity_rad_s_; }
  // Group delay of the estimate, N·T/2.
  float delay_s() const noexcept;

 private:
  std::int64_t history_[kMaxWindow + 1] = {};
  std::size_t window_ = 1;
  std::size_t head_ = 0;    // index of the newest sample
  std::size_t filled_ = 1;  // samples held (<= window_ + 1)
  float rad_per_count_ = 0.0F;
  float period_s_ = 0.001F;
  float velocity_rad_s_ = 0.0F;
};

}  // namespace coopnav::firmware

// coopnav/firmware/core/periodic.hpp — a divider of the control tick for
// periodic telemetry (odometry every 10 ticks, heartbeat every 100, ...).
//
// due() returns true once every period_ticks calls; restart() makes the next
// due() come period_ticks calls later (used after an event-driven send so the
// rate stays at its cycle time). Memory: 8 bytes. O(1), real-time safe.
#pragma once

#include <cstdint>

namespace coopnav::firmware {

class Periodic {
 public:
  explicit constexpr Periodic(std::uint32_t period_ticks = 1) noexcept
      : period_ticks_(period_ticks == 0 ? 1 : period_ticks) {}

  bool due() noexcept {
    if (++count_ >= period_ticks_) {
      count_ = 0;
      return true;
    }
    return false;
  }
  void restart() noexcept { count_ = 0; }
  std::uint32_t period_ticks() const noexcept { return period_ticks_; }

 private:
  std::uint32_t period_ticks_;
  std::uint32_t count_ = 0;
};

}  // namespace coopnav::firmware

// coopnav/firmware/core/command_watchdog.hpp — the command timeout, counted
// in control ticks (the core has no clock of its own).
//
// feed() in the tick a valid command was processed; advance() once per tick
// afterwards. expired() becomes true in the tick in which timeout_ticks ticks
// have passed since the last feed: a command processed at tick k expires at
// tick k + timeout_ticks. Since a frame waits at most one period before the
// tick processes it, the stop follows the command's arrival by at most
// timeout + one control period. Memory: 12 bytes. O(1), real-time safe.
#pragma once

#include <cstdint>

namespace coopnav::firmware {

class CommandWatchdog {
 public:
  void configure(std::uint32_t timeout_ticks) noexcept {
    timeout_ticks_ = timeout_ticks;
    elapsed_ticks_ = 0;
    fed_ = false;
  }
  void feed() noexcept {
    elapsed_ticks_ = 0;
    fed_ = true;
  }
  // Counts one tick; call after feed() for the same tick.
  void advance() noexcept {
    if (elapsed_ticks_ < UINT32_MAX) ++elapsed_ticks_;
  }
  // Ticks since the last feed(), counting the current tick once advanced.
  std::uint32_t elapsed_ticks() const noexcept { return elapsed_ticks_; }
  bool ever_fed() const noexcept { return fed_; }
  bool expired() const noexcept { return fed_ && elapsed_ticks_ >= timeout_ticks_; }

 private:
  std::uint32_t timeout_ticks_ = 100;
  std::uint32_t elapsed_ticks_ = 0;
  bool fed_ = false;
};

}  // namespace coopnav::firmware

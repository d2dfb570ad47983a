// coopnav/firmware/hal/watchdog.hpp — the independent hardware watchdog (IWDG
// on the STM32; a deadline checked by the POSIX port's loop).
//
// The core kicks it once per completed tick, so a hung tick resets the board.
// kick() is noexcept, O(1) and real-time safe; start() is for start-up.
#pragma once

#include <cstdint>

namespace coopnav::firmware::hal {

class Watchdog {
 public:
  // Starts the watchdog with a timeout of about timeout_ms; it cannot be
  // stopped afterwards (as the IWDG).
  virtual void start(std::uint32_t timeout_ms) noexcept = 0;
  virtual void kick() noexcept = 0;
  // True when the last reset was caused by this watchdog (reported in ErrorFlags bit3).
  virtual bool caused_last_reset() const noexcept = 0;

 protected:
  Watchdog() = default;
  ~Watchdog() = default;
  Watchdog(const Watchdog&) = default;
  Watchdog& operator=(const Watchdog&) = default;
};

}  // namespace coopnav::firmware::hal

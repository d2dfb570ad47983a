// coopnav/firmware/posix/posix_devices.hpp — the 1 kHz tick and the
// independent watchdog of the POSIX port.
//
// PosixTickSource: absolute deadlines on CLOCK_MONOTONIC (clock_nanosleep with
// TIMER_ABSTIME), so the period does not drift with the tick's execution
// time. When the process falls behind (preemption), wait_next() returns at
// once for each missed deadline, up to kMaxCatchUpTicks in a row, so the
// core's tick-counted timeouts stay on wall time; beyond that the missed
// deadlines are skipped and counted. request_stop() (async-signal safe) ends
// the loop. wait_next() is the loop's only blocking call; no heap.
//
// PosixWatchdog: a POSIX timer (timer_create, CLOCK_MONOTONIC) re-armed by
// every kKickDivider-th kick() (every 10 ms at 1 kHz: one system call per 10
// ticks, not per tick); if it fires, the process aborts — the POSIX
// equivalent of an IWDG reset. The effective timeout is therefore between
// timeout - 9 ms and timeout. kick() is allocation free.
#pragma once

#include <atomic>
#include <cstdint>
#include <ctime>

#include "coopnav/firmware/hal/tick_source.hpp"
#include "coopnav/firmware/hal/watchdog.hpp"

namespace coopnav::firmware::posix {

class PosixTickSource final : public hal::TickSource {
 public:
  static constexpr std::int64_t kPeriodNs = 1'000'000'000 / kTickHz;
  static constexpr std::uint32_t kMaxCatchUpTicks = 200;  // 200 ms of stall are caught up

  PosixTickSource() noexcept;
  hal::TickStatus wait_next() noexcept override;
  std::uint64_t ticks() const noexcept override { return ticks_; }
  std::uint64_t missed_ticks() const noexcept override { return missed_; }
  void request_stop() noexcept { stop_.store(true, std::memory_order_relaxed); }
  // Restarts the schedule from now (call right before the loop).
  void restart() noexcept;
  // Nanoseconds the last wake-up came after its deadline (scheduling latency).
  std::int64_t last_lateness_ns() const noexcept { return lateness_ns_; }

 private:
  std::atomic<bool> stop_{false};
  timespec deadline_{};
  std::uint64_t ticks_ = 0;
  std::uint64_t missed_ = 0;
  std::uint32_t catch_up_ = 0;
  std::int64_t lateness_ns_ = 0;
};

class PosixWatchdog final : public hal::Watchdog {
 public:
  PosixWatchdog() noexcept = default;
  ~PosixWatchdog();
  PosixWatchdog(const PosixWatchdog&) = delete;
  PosixWatchdog& operator=(const PosixWatchdog&) = delete;

  // Creates the timer (start-up). A failure leaves the watchdog inactive.
  static constexpr std::uint32_t kKickDivider = 10;

  void start(std::uint32_t timeout_ms) noexcept override;
  void kick() noexcept override;
  bool caused_last_reset() const noexcept override { return false; }  // a process has no reset history
  bool active() const noexcept { return active_; }
  // Port only (the IWDG cannot be stopped): disarms the timer for a clean exit.
  void disarm() noexcept;

 private:
  timer_t timer_{};
  itimerspec interval_{};
  std::uint32_t kicks_ = 0;
  bool active_ = false;
};

// Nanoseconds on CLOCK_MONOTONIC.
std::int64_t monotonic_ns() noexcept;

}  // namespace coopnav::firmware::posix

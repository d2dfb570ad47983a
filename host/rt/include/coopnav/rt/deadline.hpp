// coopnav/rt/deadline.hpp — deadline arithmetic of the fixed-period loop.
//
// The loop sleeps to absolute deadlines (clock_nanosleep(CLOCK_MONOTONIC,
// TIMER_ABSTIME)) and advances next += period. When a cycle overruns so far
// that one or more deadlines have already passed, those cycles are skipped
// explicitly and counted, never run back-to-back to "catch up".
//
// Header-only, constant time, no allocation, real-time safe.
#pragma once

#include <cstdint>

namespace coopnav::rt {

struct DeadlineStep {
  std::int64_t next_deadline_ns;  // the next deadline still in the future (> now)
  std::uint64_t missed_cycles;    // deadlines that passed while the last cycle ran
};

// Given the deadline the cycle that just ran was released at, the period and
// the time the cycle finished, returns the next deadline to sleep to and how
// many deadlines were missed (0 when the cycle finished within its period).
// Preconditions: period_ns > 0.
constexpr DeadlineStep next_deadline(std::int64_t released_at_ns, std::int64_t period_ns,
                                     std::int64_t now_ns) noexcept {
  const std::int64_t next = released_at_ns + period_ns;
  if (now_ns < next) return {next, 0};
  // Deadlines next, next + period, ... up to and including now have passed.
  const std::int64_t late_ns = now_ns - next;
  const std::uint64_t missed = static_cast<std::uint64_t>(late_ns / period_ns) + 1u;
  return {next + static_cast<std::int64_t>(missed) * period_ns, missed};
}

}  // namespace coopnav::rt

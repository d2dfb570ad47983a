// Internal: CLOCK_MONOTONIC / CLOCK_REALTIME in nanoseconds, deadline arithmetic.
// No allocation, one vDSO call, real-time safe.
#pragma once

#include <time.h>

#include <cstdint>

namespace coopnav::can::detail {

inline std::uint64_t monotonic_now_ns() noexcept {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<std::uint64_t>(ts.tv_sec) * 1'000'000'000ULL + static_cast<std::uint64_t>(ts.tv_nsec);
}

inline std::uint64_t realtime_now_ns() noexcept {
  timespec ts{};
  clock_gettime(CLOCK_REALTIME, &ts);
  return static_cast<std::uint64_t>(ts.tv_sec) * 1'000'000'000ULL + static_cast<std::uint64_t>(ts.tv_nsec);
}

// A CLOCK_REALTIME time stamp taken a moment ago, moved to CLOCK_MONOTONIC
// with the clocks' offset now (exact unless the real-time clock was stepped
// in between). Two vDSO calls.
inline std::uint64_t realtime_stamp_to_monotonic_ns(std::uint64_t realtime_ns) noexcept {
  const std::uint64_t mono = monotonic_now_ns();
  const std::uint64_t real = realtime_now_ns();
  const std::uint64_t age = real > realtime_ns ? real - realtime_ns : 0;
  return mono > age ? mono - age : 0;
}

// now + timeout, saturating (a huge timeout means "wait for ever").
inline std::uint64_t deadline_after(std::uint64_t now_ns, std::uint64_t timeout_ns) noexcept {
  return timeout_ns > UINT64_MAX - now_ns ? UINT64_MAX : now_ns + timeout_ns;
}

inline timespec to_timespec(std::uint64_t duration_ns) noexcept {
  timespec ts{};
  ts.tv_sec = static_cast<time_t>(duration_ns / 1'000'000'000ULL);
  ts.tv_nsec = static_cast<long>(duration_ns % 1'000'000'000ULL);
  return ts;
}

}  // namespace coopnav::can::detail

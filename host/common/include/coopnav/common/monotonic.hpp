// coopnav/common/monotonic.hpp — CLOCK_MONOTONIC read and a plain sleep, for
// the threads around the loop (IR link, SocketCAN port, tools). The loop's
// own clock is rt::MonotonicClock (rt/periodic_loop.hpp).
//
// O(1), no allocation; monotonic_ns() is real-time safe, sleep_ns() blocks
// (never call it on the loop thread).
#pragma once

#include <time.h>

#include <cstdint>

namespace coopnav {

inline std::int64_t monotonic_ns() noexcept {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<std::int64_t>(ts.tv_sec) * 1'000'000'000 + ts.tv_nsec;
}

// Sleeps `ns` (<= 0: returns at once), resumed after a signal for the rest.
inline void sleep_ns(std::int64_t ns) noexcept {
  if (ns <= 0) return;
  timespec ts{static_cast<time_t>(ns / 1'000'000'000), static_cast<long>(ns % 1'000'000'000)};
  while (nanosleep(&ts, &ts) != 0) {
  }
}

}  // namespace coopnav

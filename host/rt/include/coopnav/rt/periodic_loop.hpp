// coopnav/rt/periodic_loop.hpp — the fixed-period executive of the host loop.
//
// run() calls `cycle` once per period on absolute deadlines (the clock's
// sleep_until: clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME) for the wall
// clock; an instant jump for simulated lock-step time), next += period. A
// cycle that ends after one or more later deadlines skips those cycles
// explicitly: they are counted as overruns and missed cycles, never run
// back-to-back to catch up. Each cycle's wake-up latency (actual start minus
// its deadline) and execution time go into fixed-size histograms.
//
// Memory: two LatencyHistogram (~164 KiB) inline, nothing on the heap.
// run() does not allocate; it is as real-time safe as the clock and the cycle.
#pragma once

#include <cstdint>
#include <ctime>

#include "coopnav/rt/deadline.hpp"
#include "coopnav/rt/latency_histogram.hpp"

namespace coopnav::rt {

// CLOCK_MONOTONIC with absolute-deadline sleeps.
struct MonotonicClock {
  std::int64_t now_ns() const noexcept {
    timespec ts{};
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return static_cast<std::int64_t>(ts.tv_sec) * 1'000'000'000 + ts.tv_nsec;
  }
  void sleep_until(std::int64_t deadline_ns) const noexcept {
    timespec ts{static_cast<time_t>(deadline_ns / 1'000'000'000), static_cast<long>(deadline_ns % 1'000'000'000)};
    while (clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &ts, nullptr) != 0) {
    }
  }
};

// Simulated time for lock-step runs: sleeping jumps to the deadline; the cycle
// may advance time itself (advance()) to model its own execution time.
struct SimulatedClock {
  std::int64_t t_ns = 0;
  std::int64_t now_ns() const noexcept { return t_ns; }
  void sleep_until(std::int64_t deadline_ns) noexcept {
    if (deadline_ns > t_ns) t_ns = deadline_ns;
  }
  void advance(std::int64_t dt_ns) noexcept { t_ns += dt_ns; }
};

struct LoopStats {
  std::uint64_t cycles = 0;         // cycles run
  std::uint64_t overruns = 0;       // cycles that ended after the next deadline
  std::uint64_t missed_cycles = 0;  // deadlines skipped because of overruns
  LatencyHistogram wakeup_latency;  // start - deadline
  LatencyHistogram execution;       // end - start
};

// Why a cycle function asks the loop to stop (or not).
enum class CycleResult { kContinue, kStop };

template <typename Clock>
class PeriodicLoop {
 public:
  PeriodicLoop(Clock& clock, std::int64_t period_ns) noexcept : clock_(clock), period_ns_(period_ns) {}

  // Runs until `cycle(cycle_index, deadline_ns)` returns kStop or max_cycles ran
  // (0 = no limit). The first deadline is one period from now.
  template <typename Cycle>
  void run(Cycle&& cycle, std::uint64_t max_cycles = 0) noexcept {
    std::int64_t deadline = clock_.now_ns() + period_ns_;
    for (std::uint64_t i = 0; max_cycles == 0 || i < max_cycles; ++i) {
      clock_.sleep_until(deadline);
      const std::int64_t start = clock_.now_ns();
      const CycleResult r = cycle(stats_.cycles, deadline);
      const std::int64_t end = clock_.now_ns();
      ++stats_.cycles;
      stats_.wakeup_latency.add(start - deadline);
      stats_.execution.add(end - start);
      const DeadlineStep step = next_deadline(deadline, period_ns_, end);
      if (step.missed_cycles > 0) {
        ++stats_.overruns;
        stats_.missed_cycles += step.missed_cycles;
      }
      deadline = step.next_deadline_ns;
      if (r == CycleResult::kStop) break;
    }
  }

  const LoopStats& stats() const noexcept { return stats_; }
  std::int64_t period_ns() const noexcept { return period_ns_; }

 private:
  Clock& clock_;
  std::int64_t period_ns_;
  LoopStats stats_;
};

}  // namespace coopnav::rt

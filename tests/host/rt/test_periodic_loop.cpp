#include <CppUTest/TestHarness.h>

#include <memory>
#include <vector>

#include "coopnav/rt/periodic_loop.hpp"

using namespace coopnav::rt;

namespace {
constexpr std::int64_t kPeriod = 20'000'000;
}

TEST_GROUP(PeriodicLoop) { SimulatedClock clock; };

TEST(PeriodicLoop, RunsOnAbsoluteDeadlinesOnePeriodApart) {
  auto loop = std::make_unique<PeriodicLoop<SimulatedClock>>(clock, kPeriod);
  std::vector<std::int64_t> starts;
  starts.reserve(5);
  loop->run(
      [&](std::uint64_t, std::int64_t) {
        starts.push_back(clock.now_ns());
        clock.advance(3'000'000);  // 3 ms of work
        return CycleResult::kContinue;
      },
      5);
  LONGS_EQUAL(5, starts.size());
  for (std::size_t i = 0; i < starts.size(); ++i) {
    LONGLONGS_EQUAL(static_cast<std::int64_t>(i + 1) * kPeriod, starts[i]);  // no drift from the work time
  }
  UNSIGNED_LONGLONGS_EQUAL(0, loop->stats().overruns);
  LONGLONGS_EQUAL(3'000'000, loop->stats().execution.max_ns());
}

TEST(PeriodicLoop, AnOverrunSkipsTheMissedCyclesExplicitly) {
  auto loop = std::make_unique<PeriodicLoop<SimulatedClock>>(clock, kPeriod);
  std::vector<std::int64_t> deadlines;
  deadlines.reserve(4);
  loop->run(
      [&](std::uint64_t i, std::int64_t deadline) {
        deadlines.push_back(deadline);
        clock.advance(i == 1 ? 2 * kPeriod + 1 : 1'000'000);  // cycle 1 runs 2.x periods
        return CycleResult::kContinue;
      },
      4);
  // Deadlines 1, 2, [3, 4 skipped], 5, 6 periods.
  LONGLONGS_EQUAL(1 * kPeriod, deadlines[0]);
  LONGLONGS_EQUAL(2 * kPeriod, deadlines[1]);
  LONGLONGS_EQUAL(5 * kPeriod, deadlines[2]);
  LONGLONGS_EQUAL(6 * kPeriod, deadlines[3]);
  UNSIGNED_LONGLONGS_EQUAL(1, loop->stats().overruns);
  UNSIGNED_LONGLONGS_EQUAL(2, loop->stats().missed_cycles);
}

TEST(PeriodicLoop, StopsWhenTheCycleSaysSo) {
  auto loop = std::make_unique<PeriodicLoop<SimulatedClock>>(clock, kPeriod);
  loop->run([](std::uint64_t i, std::int64_t) { return i == 2 ? CycleResult::kStop : CycleResult::kContinue; });
  UNSIGNED_LONGLONGS_EQUAL(3, loop->stats().cycles);
}

TEST(PeriodicLoop, WallClockLoopKeepsItsPeriodOnAverage) {
  MonotonicClock wall;
  auto loop = std::make_unique<PeriodicLoop<MonotonicClock>>(wall, 2'000'000);  // 2 ms
  const std::int64_t t0 = wall.now_ns();
  loop->run([](std::uint64_t, std::int64_t) { return CycleResult::kContinue; }, 50);
  const std::int64_t elapsed = wall.now_ns() - t0;
  // 50 cycles of 2 ms: the last deadline is 100 ms after t0, and the loop
  // sleeps to absolute deadlines, so it cannot finish early.
  CHECK(elapsed >= 100'000'000);
  CHECK(loop->stats().wakeup_latency.min_ns() >= 0);
}

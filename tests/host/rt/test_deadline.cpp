#include <CppUTest/TestHarness.h>

#include "coopnav/rt/deadline.hpp"

using coopnav::rt::next_deadline;

namespace {
constexpr std::int64_t kPeriod = 20'000'000;  // 20 ms
constexpr std::int64_t kRelease = 1'000'000'000;
}  // namespace

TEST_GROUP(Deadline){};

TEST(Deadline, OnTimeCycleAdvancesByOnePeriod) {
  const auto step = next_deadline(kRelease, kPeriod, kRelease + 5'000'000);
  LONGLONGS_EQUAL(kRelease + kPeriod, step.next_deadline_ns);
  UNSIGNED_LONGLONGS_EQUAL(0, step.missed_cycles);
}

TEST(Deadline, CycleEndingOneNanosecondBeforeTheDeadlineMissesNothing) {
  const auto step = next_deadline(kRelease, kPeriod, kRelease + kPeriod - 1);
  UNSIGNED_LONGLONGS_EQUAL(0, step.missed_cycles);
}

TEST(Deadline, CycleEndingExactlyAtTheDeadlineMissesIt) {
  const auto step = next_deadline(kRelease, kPeriod, kRelease + kPeriod);
  UNSIGNED_LONGLONGS_EQUAL(1, step.missed_cycles);
  LONGLONGS_EQUAL(kRelease + 2 * kPeriod, step.next_deadline_ns);
}

TEST(Deadline, LongOverrunSkipsEveryPassedDeadline) {
  // Finished 3.5 periods after release: deadlines at +1, +2, +3 periods passed.
  const auto step = next_deadline(kRelease, kPeriod, kRelease + 7 * kPeriod / 2);
  UNSIGNED_LONGLONGS_EQUAL(3, step.missed_cycles);
  LONGLONGS_EQUAL(kRelease + 4 * kPeriod, step.next_deadline_ns);
}

TEST(Deadline, NextDeadlineIsAlwaysInTheFutureAndOnTheGrid) {
  for (std::int64_t late = 0; late < 10 * kPeriod; late += kPeriod / 7) {
    const std::int64_t now = kRelease + late;
    const auto step = next_deadline(kRelease, kPeriod, now);
    CHECK(step.next_deadline_ns > now);
    LONGLONGS_EQUAL(0, (step.next_deadline_ns - kRelease) % kPeriod);
    CHECK(step.next_deadline_ns - now <= kPeriod);
  }
}

// Encoder extension (16 → 64 bit) and the velocity estimator.
#include <CppUTest/TestHarness.h>

#include <cstdint>
#include <numbers>

#include "coopnav/firmware/core/encoder_tracker.hpp"
#include "coopnav/firmware/core/velocity_estimator.hpp"

using coopnav::firmware::EncoderTracker;
using coopnav::firmware::VelocityEstimator;

TEST_GROUP(EncoderTracker) { EncoderTracker tracker; };

TEST(EncoderTracker, CountsForwardAcrossTheWrapWithoutLoss) {
  tracker.reset(65530);
  std::uint16_t raw = 65530;
  for (int i = 0; i < 20; ++i) tracker.update(++raw);  // 65531 ... 65535, 0, 1, ... 14
  LONGLONGS_EQUAL(20, tracker.position_counts());
}

TEST(EncoderTracker, CountsBackwardAcrossTheWrapWithoutLoss) {
  tracker.reset(5);
  std::uint16_t raw = 5;
  for (int i = 0; i < 20; ++i) tracker.update(--raw);  // 4 ... 0, 65535, ... 65521
  LONGLONGS_EQUAL(-20, tracker.position_counts());
}

TEST(EncoderTracker, LargeStepsBelowHalfTheRangeAreExact) {
  tracker.reset(0);
  std::uint16_t raw = 0;
  std::int64_t expected = 0;
  for (int i = 0; i < 10; ++i) {  // ten steps of +30000: the counter wraps several times
    raw = static_cast<std::uint16_t>(raw + 30000u);
    tracker.update(raw);
    expected += 30000;
  }
  LONGLONGS_EQUAL(expected, tracker.position_counts());
  for (int i = 0; i < 10; ++i) {
    raw = static_cast<std::uint16_t>(raw - 30000u);
    tracker.update(raw);
  }
  LONGLONGS_EQUAL(0, tracker.position_counts());
}

TEST(EncoderTracker, PositionGoesBeyondThirtyTwoBits) {
  tracker.reset(0);
  std::uint16_t raw = 0;
  // 2^32 + 10 counts in steps of 16384.
  const std::int64_t target = (std::int64_t{1} << 32) + 16384 * 4;
  while (tracker.position_counts() < target) {
    raw = static_cast<std::uint16_t>(raw + 16384u);
    tracker.update(raw);
  }
  LONGLONGS_EQUAL(target, tracker.position_counts());
}

TEST_GROUP(VelocityEstimator) { VelocityEstimator estimator; };

TEST(VelocityEstimator, ConstantSpeedGivesTheExactVelocity) {
  // 1024 counts per revolution, 8 counts per 1 ms tick = 8000 counts/s
  CHECK(estimator.configure(8, 1024.0F, 0.001F, 0));
  std::int64_t position = 0;
  for (int i = 0; i < 50; ++i) estimator.update(position += 8);
  const double expected = 8000.0 / 1024.0 * 2.0 * std::numbers::pi;
  DOUBLES_EQUAL(expected, static_cast<double>(estimator.velocity_rad_s()), 1e-3);
}

TEST(VelocityEstimator, DelayIsHalfTheWindow) {
  CHECK(estimator.configure(8, 1024.0F, 0.001F, 0));
  DOUBLES_EQUAL(0.004, static_cast<double>(estimator.delay_s()), 1e-9);
}

TEST(VelocityEstimator, StepInSpeedIsFullyVisibleAfterTheWindow) {
  CHECK(estimator.configure(4, 1000.0F, 0.001F, 0));
  std::int64_t position = 0;
  estimator.update(position);
  // Speed jumps from 0 to 10 counts/tick; after 4 ticks the window holds only the new speed.
  for (int i = 0; i < 3; ++i) estimator.update(position += 10);
  const double full = 10000.0 / 1000.0 * 2.0 * std::numbers::pi;
  CHECK(static_cast<double>(estimator.velocity_rad_s()) < full * 0.99);
  estimator.update(position += 10);
  DOUBLES_EQUAL(full, static_cast<double>(estimator.velocity_rad_s()), 1e-3);
}

TEST(VelocityEstimator, RejectsWindowOutOfRange) {
  CHECK_FALSE(estimator.configure(0, 1000.0F, 0.001F, 0));
  CHECK_FALSE(estimator.configure(VelocityEstimator::kMaxWindow + 1, 1000.0F, 0.001F, 0));
  CHECK_FALSE(estimator.configure(4, 0.0F, 0.001F, 0));
}

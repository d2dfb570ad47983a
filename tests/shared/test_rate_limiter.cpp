// Rate limiter: bounded step per period in both directions, exact arrival.
#include <CppUTest/TestHarness.h>

#include <limits>

#include "coopnav/shared/rate_limiter.hpp"

TEST_GROUP(RateLimiter) {
  coopnav::RateLimiter limiter;
  void setup() override { CHECK(limiter.configure(10.0F, 0.001F)); }  // 10 units/s at 1 kHz
};

TEST(RateLimiter, RisesByAtMostRateTimesPeriod) {
  DOUBLES_EQUAL(0.01, static_cast<double>(limiter.step(5.0F)), 1e-6);
  CHECK(limiter.limiting());
}

TEST(RateLimiter, ReachesTargetAfterDistanceOverRate) {
  int steps = 0;
  while (limiter.step(1.0F) != 1.0F && steps < 1000) ++steps;
  // 1 unit at 10 units/s = 100 periods (the last one lands exactly).
  CHECK(steps >= 98 && steps <= 100);
  CHECK_FALSE(limiter.limiting());
}

TEST(RateLimiter, FallsAsFastAsItRises) {
  limiter.reset(1.0F);
  DOUBLES_EQUAL(0.99, static_cast<double>(limiter.step(-1.0F)), 1e-6);
}

TEST(RateLimiter, NonFiniteTargetHoldsTheValue) {
  limiter.reset(0.5F);
  DOUBLES_EQUAL(0.5, static_cast<double>(limiter.step(std::numeric_limits<float>::quiet_NaN())), 0.0);
}

TEST(RateLimiter, RejectsNonPositiveRate) {
  CHECK_FALSE(limiter.configure(0.0F, 0.001F));
  CHECK_FALSE(limiter.configure(1.0F, -1.0F));
  DOUBLES_EQUAL(0.01, static_cast<double>(limiter.max_step()), 1e-7);
}

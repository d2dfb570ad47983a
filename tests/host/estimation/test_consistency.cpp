// The χ² band of a mean NEES (consistency.hpp) against tabulated quantiles.
#include <CppUTest/TestHarness.h>

#include "coopnav/estimation/consistency.hpp"

using namespace coopnav::estimation;

TEST_GROUP(Consistency){};

TEST(Consistency, BandOfTenRunsOfThreeDofMatchesTheChiSquareTable) {
  // χ²₃₀: 16.791 (2.5 %), 46.979 (97.5 %); the mean of 10 runs divides by 10.
  const Chi2Band b = nees_band_95(3, 10);
  DOUBLES_EQUAL(1.6791, b.low, 0.002);
  DOUBLES_EQUAL(4.6979, b.high, 0.002);
  CHECK(b.contains(3.0));
  CHECK_FALSE(b.contains(1.6));
  CHECK_FALSE(b.contains(4.8));
}

TEST(Consistency, BandOfTwentyRunsIsTheOneDocsSlamQuotes) {
  // χ²₆₀ / 20: [2.024, 4.165] (docs/slam.md).
  const Chi2Band b = nees_band_95(3, 20);
  DOUBLES_EQUAL(2.024, b.low, 0.003);
  DOUBLES_EQUAL(4.165, b.high, 0.003);
}

TEST(Consistency, BandNarrowsWithMoreRunsAndStaysAroundTheDof) {
  const Chi2Band one = nees_band_95(3, 1), many = nees_band_95(3, 100);
  CHECK(one.low < many.low);
  CHECK(one.high > many.high);
  CHECK(many.contains(3.0));
  // One run: χ²₃ 97.5 % is 9.348 (Wilson–Hilferty: 9.32).
  DOUBLES_EQUAL(9.348, one.high, 0.05);
}

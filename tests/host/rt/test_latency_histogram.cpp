#include <CppUTest/TestHarness.h>

#include "coopnav/rt/latency_histogram.hpp"

using coopnav::rt::LatencyHistogram;

TEST_GROUP(LatencyHistogram) {
  LatencyHistogram* h = nullptr;
  void setup() override { h = new LatencyHistogram(); }
  void teardown() override { delete h; }
};

TEST(LatencyHistogram, EmptyReportsZeros) {
  UNSIGNED_LONGLONGS_EQUAL(0, h->count());
  LONGLONGS_EQUAL(0, h->percentile_ns(0.99));
  LONGLONGS_EQUAL(0, h->min_ns());
}

TEST(LatencyHistogram, KeepsExactMinMeanMax) {
  h->add(1'500);
  h->add(2'500);
  h->add(50'000'000);
  LONGLONGS_EQUAL(1'500, h->min_ns());
  LONGLONGS_EQUAL(50'000'000, h->max_ns());
  DOUBLES_EQUAL((1'500.0 + 2'500.0 + 50'000'000.0) / 3.0, h->mean_ns(), 1e-6);
}

TEST(LatencyHistogram, PercentilesAreExactToTheMicrosecondBelowOneMillisecond) {
  // 1000 samples 1 µs .. 1000 µs (each just inside its bucket).
  for (int us = 1; us <= 1000; ++us) h->add(us * 1'000 - 1);
  LONGLONGS_EQUAL(990'000, h->percentile_ns(0.99));
  LONGLONGS_EQUAL(500'000, h->percentile_ns(0.50));
}

TEST(LatencyHistogram, OneOutlierShowsInTheTailOnly) {
  for (int i = 0; i < 999; ++i) h->add(10'000);
  h->add(30'000'000);
  LONGLONGS_EQUAL(11'000, h->percentile_ns(0.99));
  LONGLONGS_EQUAL(30'000'000, h->percentile_ns(1.0));
}

TEST(LatencyHistogram, OverflowBucketReportsTheExactMax) {
  h->add(250'000'000);
  LONGLONGS_EQUAL(250'000'000, h->percentile_ns(0.999));
}

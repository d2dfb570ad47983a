#include <CppUTest/TestHarness.h>

#include <atomic>
#include <cstdint>
#include <thread>

#include "coopnav/shared/spsc_ring.hpp"

using coopnav::SpscRing;

TEST_GROUP(SpscRing){};

TEST(SpscRing, PopsInPushOrder) {
  SpscRing<int, 4> ring;
  CHECK_TRUE(ring.push(1));
  CHECK_TRUE(ring.push(2));
  int v = 0;
  CHECK_TRUE(ring.pop(v));
  LONGS_EQUAL(1, v);
  CHECK_TRUE(ring.pop(v));
  LONGS_EQUAL(2, v);
  CHECK_FALSE(ring.pop(v));
}

TEST(SpscRing, RefusesAndCountsPushesWhenFull) {
  SpscRing<int, 4> ring;
  for (int i = 0; i < 4; ++i) CHECK_TRUE(ring.push(i));
  CHECK_FALSE(ring.push(99));
  UNSIGNED_LONGS_EQUAL(1, ring.dropped());
  UNSIGNED_LONGS_EQUAL(4, ring.size());
  int v = -1;
  CHECK_TRUE(ring.pop(v));
  LONGS_EQUAL(0, v);  // the refused value did not overwrite the oldest
}

TEST(SpscRing, IndicesSurviveWrapAround) {
  SpscRing<std::uint32_t, 8> ring;
  std::uint32_t v = 0;
  for (std::uint32_t i = 0; i < 100'000; ++i) {
    CHECK_TRUE(ring.push(i));
    CHECK_TRUE(ring.pop(v));
    if (v != i) FAIL("value out of order after wrap");
  }
}

// Under concurrent load, every value pushed is popped exactly once, in order.
TEST(SpscRing, ConcurrentProducerAndConsumerLoseNothing) {
  static SpscRing<std::uint64_t, 64> ring;
  constexpr std::uint64_t kCount = 200'000;
  std::atomic<bool> in_order{true};
  std::thread consumer([&] {
    std::uint64_t expected = 0, v = 0;
    while (expected < kCount) {
      if (ring.pop(v)) {
        if (v != expected) in_order = false;
        ++expected;
      }
    }
  });
  std::uint64_t pushed = 0;
  while (pushed < kCount) {
    if (ring.push(pushed)) ++pushed;
  }
  consumer.join();
  CHECK_TRUE(in_order.load());
  CHECK_TRUE(ring.empty());
}

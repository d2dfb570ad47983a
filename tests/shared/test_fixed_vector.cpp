// FixedVector: capacity at compile time, a push past it refused, order kept,
// no heap (the allocation counter sees none).
#include <CppUTest/TestHarness.h>

#include "allocation_counter.hpp"
#include "coopnav/shared/fixed_vector.hpp"

using coopnav::FixedVector;

TEST_GROUP(FixedVector){};

TEST(FixedVector, PushesUpToItsCapacityAndRefusesTheNext) {
  FixedVector<int, 3> v;
  CHECK_TRUE(v.empty());
  LONGS_EQUAL(3, v.capacity());
  CHECK_TRUE(v.push_back(1));
  CHECK_TRUE(v.push_back(2));
  CHECK_TRUE(v.push_back(3));
  CHECK_TRUE(v.full());
  CHECK_FALSE(v.push_back(4));
  LONGS_EQUAL(3, v.size());
  LONGS_EQUAL(3, v.back());
  int sum = 0;
  for (const int x : v) sum += x;
  LONGS_EQUAL(6, sum);
}

TEST(FixedVector, EraseKeepsTheOrderTruncateAndPopShrink) {
  FixedVector<int, 5> v;
  for (int i = 0; i < 5; ++i) v.push_back(10 * i);
  v.erase(1);
  LONGS_EQUAL(4, v.size());
  LONGS_EQUAL(0, v[0]);
  LONGS_EQUAL(20, v[1]);
  LONGS_EQUAL(40, v[3]);
  v.erase(9);  // out of range: nothing
  LONGS_EQUAL(4, v.size());
  v.truncate(2);
  LONGS_EQUAL(2, v.size());
  v.truncate(7);
  LONGS_EQUAL(2, v.size());
  v.pop_back();
  v.pop_back();
  v.pop_back();
  CHECK_TRUE(v.empty());
  CHECK_TRUE(v.push_back(7));
  v.clear();
  CHECK_TRUE(v.empty());
}

TEST(FixedVector, InsertKeepsTheOrderAndRefusesWhenFull) {
  FixedVector<int, 4> v;
  CHECK_TRUE(v.insert(0, 3));
  CHECK_TRUE(v.insert(0, 1));
  CHECK_TRUE(v.insert(1, 2));
  CHECK_TRUE(v.insert(3, 4));
  CHECK_FALSE(v.insert(0, 0));  // full
  for (int i = 0; i < 4; ++i) LONGS_EQUAL(i + 1, v[static_cast<std::size_t>(i)]);
  v.pop_back();
  CHECK_FALSE(v.insert(5, 9));  // beyond the end
  LONGS_EQUAL(3, v.size());
}

TEST(FixedVector, NeverAllocates) {
  CHECK_TRUE(coopnav::test::allocation_counting_available());
  coopnav::test::start_counting_allocations();
  FixedVector<double, 64> v;
  for (int i = 0; i < 100; ++i) v.push_back(i);
  v.erase(0);
  const coopnav::test::AllocationCounts counts = coopnav::test::stop_counting_allocations();
  LONGS_EQUAL(0, counts.allocations);
  LONGS_EQUAL(63, v.size());
}

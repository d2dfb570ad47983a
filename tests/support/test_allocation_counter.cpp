// The allocation counter must see what it claims to see, or the "no
// allocation" proofs built on it prove nothing.
#include <CppUTest/TestHarness.h>

#include <cstdlib>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include <opencv2/core.hpp>

#include "allocation_counter.hpp"

using namespace coopnav::test;

namespace {
// Keeps the optimiser from removing an allocation whose result is unused.
void* volatile g_sink = nullptr;
}  // namespace

TEST_GROUP(AllocationCounter){};

TEST(AllocationCounter, SeesMallocAndFree) {
  CountAllocations count;
  void* p = std::malloc(64);
  g_sink = p;
  std::free(p);
  const AllocationCounts c = count.stop();
  UNSIGNED_LONGLONGS_EQUAL(1, c.allocations);
  UNSIGNED_LONGLONGS_EQUAL(1, c.frees);
}

TEST(AllocationCounter, SeesOperatorNewAndDelete) {
  CountAllocations count;
  auto v = std::make_unique<std::vector<int>>(100);
  g_sink = v.get();
  v.reset();
  const AllocationCounts c = count.stop();
  CHECK(c.allocations >= 2);  // the vector object and its buffer
  CHECK(c.frees >= 2);
}

TEST(AllocationCounter, SeesAllocationsInsideOpenCv) {
  CountAllocations count;
  cv::Mat m(48, 64, CV_8UC1);
  g_sink = m.data;
  m.release();
  CHECK(count.stop().allocations >= 1);
}

TEST(AllocationCounter, CountsNothingWhenNothingIsAllocated) {
  int x[16] = {};
  CountAllocations count;
  for (int i = 0; i < 16; ++i) x[i] = i * i;
  g_sink = x;
  UNSIGNED_LONGLONGS_EQUAL(0, count.stop().total());
}

TEST(AllocationCounter, CountsOnlyTheCountingThread) {
  constexpr int kOtherThreadAllocations = 1000;
  CountAllocations count;
  std::thread other([] {
    for (int i = 0; i < kOtherThreadAllocations; ++i) {
      void* p = std::malloc(32);
      g_sink = p;
      std::free(p);
    }
  });
  other.join();
  // This thread only created and joined the thread (a handful of allocations
  // at most); the other thread's thousand are not counted here.
  CHECK(count.stop().allocations < 10);
}

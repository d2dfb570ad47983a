// Counts global operator new calls while armed: the test-side proof that a
// call does not allocate (libcanard's instrumented-allocator idea).
#pragma once

#include <cstddef>

namespace coopnav::test {

// RAII: counts allocations made on any thread between construction and count().
class AllocationCounter {
 public:
  AllocationCounter() noexcept;
  ~AllocationCounter();
  AllocationCounter(const AllocationCounter&) = delete;
  AllocationCounter& operator=(const AllocationCounter&) = delete;
  std::size_t count() const noexcept;

 private:
  std::size_t start_;
};

}  // namespace coopnav::test

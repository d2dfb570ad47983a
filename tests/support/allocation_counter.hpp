// tests/support/allocation_counter.hpp — counts heap operations made by the
// calling thread while counting is on: the proof that a real-time path does
// not allocate.
//
// Every malloc, calloc, realloc, aligned allocation and free — and so every
// global operator new and delete, which go through them — is seen, from our
// code and from every library (OpenCV, Eigen, libstdc++). Two backends:
//   - sanitizer builds: ASan's __sanitizer_install_malloc_and_free_hooks;
//   - other builds: malloc/free/calloc/realloc/... interposed in the test
//     executable, forwarding to glibc's __libc_* functions.
// Link the target `coopnav_allocation_counter` into the test executable.
#pragma once

#include <cstdint>

namespace coopnav::test {

struct AllocationCounts {
  std::uint64_t allocations = 0;  // malloc, calloc, realloc, memalign, new ...
  std::uint64_t frees = 0;        // free, delete ...
  std::uint64_t total() const noexcept { return allocations + frees; }
};

// Starts counting on the calling thread (counts reset to zero).
void start_counting_allocations() noexcept;
// Stops counting on the calling thread and returns what was counted.
AllocationCounts stop_counting_allocations() noexcept;
// True when this build can count (always, on Linux with glibc or ASan).
bool allocation_counting_available() noexcept;

// RAII: counts for the lifetime of the object, on the constructing thread.
class CountAllocations {
 public:
  CountAllocations() noexcept { start_counting_allocations(); }
  ~CountAllocations() {
    if (!stopped_) stop_counting_allocations();
  }
  AllocationCounts stop() noexcept {
    stopped_ = true;
    return stop_counting_allocations();
  }
  CountAllocations(const CountAllocations&) = delete;
  CountAllocations& operator=(const CountAllocations&) = delete;

 private:
  bool stopped_ = false;
};

}  // namespace coopnav::test

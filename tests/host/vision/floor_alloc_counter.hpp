// Counts heap allocations while a FloorAllocCounter is alive, to prove that a
// real-time call allocates nothing. Under AddressSanitizer (the test build)
// every malloc, OpenCV's and operator new's included, reaches the sanitizer's
// malloc hook; without a sanitizer, operator new is counted through CppUTest's
// PlatformSpecificMalloc, which its operator new calls.
#pragma once

#include <cstddef>

#include <CppUTest/PlatformSpecificFunctions_c.h>

extern "C" int __sanitizer_install_malloc_and_free_hooks(void (*malloc_hook)(const volatile void*, std::size_t),
                                                         void (*free_hook)(const volatile void*))
    __attribute__((weak));

namespace floor_test {

inline std::size_t g_allocations = 0;
inline bool g_counting = false;
inline void* (*g_next_malloc)(std::size_t) = nullptr;

inline void on_malloc(const volatile void*, std::size_t) {
  if (g_counting) ++g_allocations;
}
inline void on_free(const volatile void*) {}
inline void* counting_malloc(std::size_t size) {
  if (g_counting) ++g_allocations;
  return g_next_malloc(size);
}

inline void install_allocation_hooks() {
  static const bool installed = [] {
    if (__sanitizer_install_malloc_and_free_hooks != nullptr &&
        __sanitizer_install_malloc_and_free_hooks(&on_malloc, &on_free) != 0) {
      return true;
    }
    g_next_malloc = PlatformSpecificMalloc;
    PlatformSpecificMalloc = &counting_malloc;
    return true;
  }();
  (void)installed;
}

class FloorAllocCounter {
 public:
  FloorAllocCounter() {
    install_allocation_hooks();
    start_ = g_allocations;
    g_counting = true;
  }
  ~FloorAllocCounter() { g_counting = false; }
  FloorAllocCounter(const FloorAllocCounter&) = delete;
  FloorAllocCounter& operator=(const FloorAllocCounter&) = delete;
  std::size_t count() const { return g_allocations - start_; }

 private:
  std::size_t start_ = 0;
};

}  // namespace floor_test

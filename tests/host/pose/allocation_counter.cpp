#include "allocation_counter.hpp"

#include <cstdarg>
#include <cstdio>

#include <CppUTest/PlatformSpecificFunctions_c.h>

#include <atomic>

// Under AddressSanitizer every malloc (also OpenCV's, also operator new) is seen
// through the sanitizer's allocation hook. Without it, operator new is counted
// through CppUTest's allocation function pointer (its operator new calls it).
extern "C" int __sanitizer_install_malloc_and_free_hooks(void (*malloc_hook)(const volatile void*, std::size_t),
                                                         void (*free_hook)(const volatile void*))
    __attribute__((weak));

namespace {

std::atomic<std::size_t> g_allocations{0};
std::atomic<int> g_armed{0};
void* (*g_platform_malloc)(std::size_t) = nullptr;

void count_one() noexcept {
  if (g_armed.load(std::memory_order_relaxed) > 0) g_allocations.fetch_add(1, std::memory_order_relaxed);
}
void sanitizer_malloc_hook(const volatile void*, std::size_t) { count_one(); }
void sanitizer_free_hook(const volatile void*) {}
void* counting_platform_malloc(std::size_t size) {
  count_one();
  return g_platform_malloc(size);
}

void install_hooks_once() {
  static const bool installed = [] {
    if (__sanitizer_install_malloc_and_free_hooks != nullptr &&
        __sanitizer_install_malloc_and_free_hooks(&sanitizer_malloc_hook, &sanitizer_free_hook) != 0) {
      return true;
    }
    g_platform_malloc = PlatformSpecificMalloc;
    PlatformSpecificMalloc = &counting_platform_malloc;
    return true;
  }();
  (void)installed;
}

}  // namespace

namespace coopnav::test {

AllocationCounter::AllocationCounter() noexcept {
  install_hooks_once();
  start_ = g_allocations.load();
  g_armed.fetch_add(1);
}
AllocationCounter::~AllocationCounter() { g_armed.fetch_sub(1); }
std::size_t AllocationCounter::count() const noexcept { return g_allocations.load() - start_; }

}  // namespace coopnav::test

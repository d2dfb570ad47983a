// Counts allocations by wrapping CppUTest's PlatformSpecificMalloc.
#include "allocation_counter.hpp"

#include <cstdarg>  // PlatformSpecificFunctions_c.h needs va_list
#include <cstddef>

#include <CppUTest/PlatformSpecificFunctions_c.h>

#include <atomic>

namespace {

std::atomic<std::size_t> g_allocations{0};
void* (*g_platform_malloc)(size_t) = nullptr;

void* counting_malloc(size_t size) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  return g_platform_malloc(size);
}

// Installed during static initialisation, before any test runs.
const bool g_installed = [] {
  g_platform_malloc = PlatformSpecificMalloc;
  PlatformSpecificMalloc = counting_malloc;
  return true;
}();

}  // namespace

std::size_t coopnav::test::allocation_count() noexcept {
  (void)g_installed;
  return g_allocations.load(std::memory_order_relaxed);
}

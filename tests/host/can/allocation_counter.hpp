// tests/host/can/allocation_counter.hpp — counts heap allocations made through
// global operator new in a CppUTest executable, to prove that real-time paths
// do not allocate (libcanard's instrumented-allocator idea).
//
// How: CppUTest replaces the global operator new (MemoryLeakWarningPlugin;
// our main turns its leak tracking off, leaving a plain allocator that calls
// the PlatformSpecificMalloc function pointer). allocation_counter.cpp wraps
// that pointer with a counter at start-up, so ASan still sees every block.
// Not counted: direct malloc() calls (coopnav_can has none) and aligned new.
#pragma once

#include <cstddef>

namespace coopnav::test {

// Allocations through operator new (and CppUTest's internal mallocs) since start-up.
std::size_t allocation_count() noexcept;

}  // namespace coopnav::test

// coopnav/rt/rt_setup.hpp — real-time set-up of the calling thread and process.
//
// Each step is optional and is reported when the system refuses it (an
// unprivileged user cannot have SCHED_FIFO or lock memory; that is a fact to
// report, not a crash). Call once at start-up from the thread that will run
// the loop, before the loop starts. Not real-time safe (system calls, and the
// heap prefault allocates and frees).
#pragma once

#include <cstddef>
#include <cstdio>

namespace coopnav::rt {

struct RtSetupRequest {
  bool sched_fifo = false;
  int fifo_priority = 80;                // 1..99
  int cpu = -1;                          // pin to this CPU; -1 = do not pin
  bool lock_memory = false;              // mlockall(MCL_CURRENT | MCL_FUTURE)
  bool tune_malloc = false;              // mallopt(M_TRIM_THRESHOLD, -1), mallopt(M_MMAP_MAX, 0)
  std::size_t prefault_stack_bytes = 0;  // touch this much stack now
  std::size_t prefault_heap_bytes = 0;   // allocate, touch and free this much heap now
};

enum class StepResult { kNotRequested, kDone, kRefused };
// "not requested", "done", "refused" (reports and summary.json). Real-time safe.
const char* to_string(StepResult r) noexcept;

struct RtSetupReport {
  StepResult sched_fifo = StepResult::kNotRequested;
  StepResult affinity = StepResult::kNotRequested;
  StepResult lock_memory = StepResult::kNotRequested;
  StepResult tune_malloc = StepResult::kNotRequested;
  StepResult prefault_stack = StepResult::kNotRequested;
  StepResult prefault_heap = StepResult::kNotRequested;
  // errno of the refusal, per step (0 when done or not requested).
  int sched_fifo_errno = 0, affinity_errno = 0, lock_memory_errno = 0;
};

RtSetupReport apply_rt_setup(const RtSetupRequest& request) noexcept;

// One line per requested step: "rt: SCHED_FIFO priority 80: refused (Operation not permitted)".
void print_rt_setup_report(const RtSetupRequest& request, const RtSetupReport& report, std::FILE* out) noexcept;

}  // namespace coopnav::rt

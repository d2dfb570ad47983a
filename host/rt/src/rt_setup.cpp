#include "coopnav/rt/rt_setup.hpp"

#include <malloc.h>
#include <pthread.h>
#include <sched.h>
#include <sys/mman.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>

namespace coopnav::rt {
namespace {

// Touches `bytes` of stack below the caller so the pages are mapped (and
// locked, after mlockall) before the loop runs. noinline so the array is
// really on the stack.
[[gnu::noinline]] void touch_stack(std::size_t bytes) noexcept {
  constexpr std::size_t kChunk = 64 * 1024;
  unsigned char buffer[kChunk];
  for (std::size_t i = 0; i < kChunk; i += 4096) buffer[i] = 0;
  // An empty asm that "reads" the buffer keeps the stores from being optimised away.
  asm volatile("" : : "r"(buffer) : "memory");
  if (bytes > kChunk) touch_stack(bytes - kChunk);
}

}  // namespace

const char* to_string(StepResult r) noexcept {
  switch (r) {
    case StepResult::kDone: return "done";
    case StepResult::kRefused: return "refused";
    case StepResult::kNotRequested: break;
  }
  return "not requested";
}

RtSetupReport apply_rt_setup(const RtSetupRequest& request) noexcept {
  RtSetupReport report;
  if (request.tune_malloc) {
    const bool ok = mallopt(M_TRIM_THRESHOLD, -1) == 1 && mallopt(M_MMAP_MAX, 0) == 1;
    report.tune_malloc = ok ? StepResult::kDone : StepResult::kRefused;
  }
  if (request.lock_memory) {
    if (mlockall(MCL_CURRENT | MCL_FUTURE) == 0) {
      report.lock_memory = StepResult::kDone;
    } else {
      report.lock_memory = StepResult::kRefused;
      report.lock_memory_errno = errno;
    }
  }
  if (request.prefault_heap_bytes > 0) {
    auto* block = static_cast<unsigned char*>(std::malloc(request.prefault_heap_bytes));
    if (block != nullptr) {
      for (std::size_t i = 0; i < request.prefault_heap_bytes; i += 4096) block[i] = 0;
      std::free(block);  // with M_TRIM_THRESHOLD -1 the pages stay in the process
      report.prefault_heap = StepResult::kDone;
    } else {
      report.prefault_heap = StepResult::kRefused;
    }
  }
  if (request.prefault_stack_bytes > 0) {
    touch_stack(request.prefault_stack_bytes);
    report.prefault_stack = StepResult::kDone;
  }
  if (request.cpu >= 0) {
    cpu_set_t set;
    CPU_ZERO(&set);
    CPU_SET(static_cast<unsigned>(request.cpu), &set);
    const int rc = pthread_setaffinity_np(pthread_self(), sizeof set, &set);
    report.affinity = rc == 0 ? StepResult::kDone : StepResult::kRefused;
    report.affinity_errno = rc;
  }
  if (request.sched_fifo) {
    sched_param param{};
    param.sched_priority = request.fifo_priority;
    const int rc = pthread_setschedparam(pthread_self(), SCHED_FIFO, &param);
    report.sched_fifo = rc == 0 ? StepResult::kDone : StepResult::kRefused;
    report.sched_fifo_errno = rc;
  }
  return report;
}

void print_rt_setup_report(const RtSetupRequest& request, const RtSetupReport& report, std::FILE* out) noexcept {
  auto line = [out](const char* what, StepResult r, int err) {
    if (r == StepResult::kNotRequested) return;
    if (err != 0) {
      std::fprintf(out, "rt: %s: %s (%s)\n", what, to_string(r), std::strerror(err));
    } else {
      std::fprintf(out, "rt: %s: %s\n", what, to_string(r));
    }
  };
  char fifo[64];
  std::snprintf(fifo, sizeof fifo, "SCHED_FIFO priority %d", request.fifo_priority);
  line(fifo, report.sched_fifo, report.sched_fifo_errno);
  char cpu[32];
  std::snprintf(cpu, sizeof cpu, "CPU affinity %d", request.cpu);
  line(cpu, report.affinity, report.affinity_errno);
  line("mlockall(MCL_CURRENT|MCL_FUTURE)", report.lock_memory, report.lock_memory_errno);
  line("mallopt(M_TRIM_THRESHOLD -1, M_MMAP_MAX 0)", report.tune_malloc, 0);
  line("prefault stack", report.prefault_stack, 0);
  line("prefault heap", report.prefault_heap, 0);
}

}  // namespace coopnav::rt

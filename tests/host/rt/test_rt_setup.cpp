#include <CppUTest/TestHarness.h>

#include <cstdio>
#include <cstring>

#include "coopnav/rt/rt_setup.hpp"

using namespace coopnav::rt;

TEST_GROUP(RtSetup){};

TEST(RtSetup, StepsNotRequestedAreNotTouchedNorPrinted) {
  const RtSetupRequest request;  // everything off
  const RtSetupReport report = apply_rt_setup(request);
  CHECK(report.sched_fifo == StepResult::kNotRequested);
  CHECK(report.lock_memory == StepResult::kNotRequested);
  char text[256] = {};
  std::FILE* out = fmemopen(text, sizeof text - 1, "w");
  print_rt_setup_report(request, report, out);
  std::fclose(out);
  STRCMP_EQUAL("", text);
}

TEST(RtSetup, PrefaultAndMallocTuningSucceedWithoutPrivileges) {
  RtSetupRequest request;
  request.tune_malloc = true;
  request.prefault_stack_bytes = 256 * 1024;
  request.prefault_heap_bytes = 1024 * 1024;
  const RtSetupReport report = apply_rt_setup(request);
#if defined(__SANITIZE_ADDRESS__)
  // ASan's allocator replaces glibc's and refuses mallopt: the report must say so.
  CHECK(report.tune_malloc == StepResult::kRefused);
#else
  CHECK(report.tune_malloc == StepResult::kDone);
#endif
  CHECK(report.prefault_stack == StepResult::kDone);
  CHECK(report.prefault_heap == StepResult::kDone);
}

TEST(RtSetup, ARefusedStepIsReportedWithItsReason) {
  RtSetupRequest request;
  request.cpu = 100000;  // no such CPU: pthread_setaffinity_np refuses with EINVAL
  const RtSetupReport report = apply_rt_setup(request);
  CHECK(report.affinity == StepResult::kRefused);
  char text[256] = {};
  std::FILE* out = fmemopen(text, sizeof text - 1, "w");
  print_rt_setup_report(request, report, out);
  std::fclose(out);
  STRCMP_CONTAINS("CPU affinity 100000: refused (Invalid argument)", text);
}

# bench_wakeup_latency: wake-up latency of the host loop's
# executive (coopnav::rt::PeriodicLoop<MonotonicClock>) against cyclictest
# (Debian's rt-tests) run in the same benchmark, one after the other, at the
# same period, cycle count and SCHED_FIFO priority, under the same background
# load. cyclictest is looked up on PATH at run time (package rt-tests).
coopnav_add_benchmark(NAME bench_wakeup_latency
  SOURCES ${CMAKE_CURRENT_LIST_DIR}/bench_wakeup_latency.cpp
  LIBS coopnav_rt Threads::Threads)

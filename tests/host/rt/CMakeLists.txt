coopnav_add_test(NAME test_rt SOURCES test_deadline.cpp test_latency_histogram.cpp test_rt_setup.cpp test_periodic_loop.cpp LIBS coopnav_rt)

coopnav_add_test(NAME test_allocation_counter SOURCES test_allocation_counter.cpp
                 LIBS coopnav_allocation_counter opencv_core Threads::Threads)

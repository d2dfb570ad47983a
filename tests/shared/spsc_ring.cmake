coopnav_add_test(NAME test_spsc_ring SOURCES ${CMAKE_CURRENT_LIST_DIR}/test_spsc_ring.cpp LIBS coopnav_shared)

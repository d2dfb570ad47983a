# Rhombus marker detector.
coopnav_add_test(NAME test_rhombus_detector
  SOURCES ${CMAKE_CURRENT_LIST_DIR}/test_rhombus_detector.cpp
  LIBS coopnav_vision coopnav_sim_render coopnav_allocation_counter coopnav_warnings
  LABELS unit TIMEOUT 300)

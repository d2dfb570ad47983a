# Rhombus marker detector (owner: marker).
coopnav_add_test(NAME test_rhombus_detector
  SOURCES ${CMAKE_CURRENT_LIST_DIR}/test_rhombus_detector.cpp
          ${CMAKE_SOURCE_DIR}/tests/host/pose/allocation_counter.cpp
  LIBS coopnav_vision coopnav_sim coopnav_warnings
  LABELS unit TIMEOUT 300)
target_include_directories(test_rhombus_detector PRIVATE ${CMAKE_SOURCE_DIR}/tests/host/pose)

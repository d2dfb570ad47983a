# The digital twin's world side (sim/twin.hpp) and the scenario/configuration
# cross-check config/twin.yaml must pass; the twin on real interfaces is HIL
# (tests/hil/run.cmake).
coopnav_add_test(NAME test_twin
  SOURCES ${CMAKE_CURRENT_LIST_DIR}/test_twin.cpp
  LIBS coopnav_sim coopnav_warnings
  LABELS unit TIMEOUT 120)
target_compile_definitions(test_twin PRIVATE COOPNAV_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

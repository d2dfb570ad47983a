# Scenario files and differential-drive ground truth.
coopnav_add_test(NAME test_scenario
  SOURCES ${CMAKE_CURRENT_LIST_DIR}/test_scenario.cpp ${CMAKE_CURRENT_LIST_DIR}/test_diffdrive_truth.cpp
  LIBS coopnav_sim_scenario coopnav_warnings
  LABELS unit TIMEOUT 60)
target_compile_definitions(test_scenario PRIVATE COOPNAV_SCENARIO_DIR="${CMAKE_SOURCE_DIR}/tools/scenarios")

# The one runner (host/runner): the loop assembled from device adapters, the
# trajectory.csv and summary.json both commands write.
coopnav_add_test(NAME test_runner
  SOURCES ${CMAKE_CURRENT_LIST_DIR}/test_trajectory_file.cpp ${CMAKE_CURRENT_LIST_DIR}/test_mission_runner.cpp
  LIBS coopnav_runner coopnav_sim coopnav_test_json coopnav_warnings
  LABELS unit TIMEOUT 120)
target_compile_definitions(test_runner PRIVATE COOPNAV_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

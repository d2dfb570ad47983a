# The thesis SLAM experiment: floor camera, pipeline, 20-seed goals and NEES.
coopnav_add_test(NAME test_slam_experiment
  SOURCES ${CMAKE_CURRENT_LIST_DIR}/test_slam_experiment.cpp
  LIBS coopnav_sim coopnav_warnings
  LABELS unit TIMEOUT 300)
target_compile_definitions(test_slam_experiment PRIVATE COOPNAV_SCENARIO_DIR="${CMAKE_SOURCE_DIR}/tools/scenarios")

# The host loop's configuration file: parser, validator, shipped examples.
# Links coopnav_sim_scenario only to compare the floor camera mount with sim::floor_camera_mount().
coopnav_add_test(NAME test_host_config_file
  SOURCES ${CMAKE_CURRENT_LIST_DIR}/test_host_config_file.cpp
  LIBS coopnav_loop coopnav_sim_scenario coopnav_warnings
  LABELS unit TIMEOUT 60)
target_compile_definitions(test_host_config_file PRIVATE COOPNAV_CONFIG_DIR="${CMAKE_SOURCE_DIR}/config")
# The odometry history the floor update uses to work from a frame's exposure.
coopnav_add_test(NAME test_odometry_history
  SOURCES ${CMAKE_CURRENT_LIST_DIR}/test_odometry_history.cpp
  LIBS coopnav_loop coopnav_allocation_counter coopnav_warnings
  LABELS unit TIMEOUT 60)
# The loop's humanoid pose path: marker pose, floor pose, gated filter; degenerate vertices.
coopnav_add_test(NAME test_humanoid_tracker
  SOURCES ${CMAKE_CURRENT_LIST_DIR}/test_humanoid_tracker.cpp
  LIBS coopnav_loop coopnav_allocation_counter coopnav_warnings
  LABELS unit TIMEOUT 60)
target_include_directories(test_humanoid_tracker PRIVATE ${CMAKE_SOURCE_DIR}/tests/host/pose)

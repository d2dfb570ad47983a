# The main job's plots (top view, x/y/θ, SLAM map) and the time-series plot.
coopnav_add_test(NAME test_mission_report
  SOURCES ${CMAKE_CURRENT_LIST_DIR}/test_mission_report.cpp ${CMAKE_CURRENT_LIST_DIR}/test_time_plot.cpp
  LIBS coopnav_telemetry coopnav_common coopnav_test_json coopnav_warnings
  LABELS unit TIMEOUT 120)

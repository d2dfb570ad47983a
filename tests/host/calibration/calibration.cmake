# Intrinsic camera calibration (docs/calibration.md).
coopnav_add_test(NAME test_calibration_core
  SOURCES test_zhang_closed_form.cpp test_reprojection.cpp test_refinement.cpp
          test_pattern_spec.cpp test_camera_file.cpp
  LIBS coopnav_calibration coopnav_sim_render
  LABELS unit TIMEOUT 120)

coopnav_add_test(NAME test_calibration_detectors
  SOURCES test_line_grid_detector.cpp test_chessboard_detector.cpp
  LIBS coopnav_calibration coopnav_sim_render
  LABELS unit TIMEOUT 400)

# Interop: against cv::calibrateCamera on the same detected points.
coopnav_add_test(NAME test_calibration_vs_opencv
  SOURCES test_calibration_vs_opencv.cpp
  LIBS coopnav_calibration coopnav_sim_render
  LABELS interop TIMEOUT 400)

# End to end: the `calibrate` subcommand, run in-process through the command
# registry (only cmd_calibrate.cpp is compiled in, not the whole executable).
coopnav_add_test(NAME test_calibrate_command
  SOURCES test_calibrate_command.cpp ${CMAKE_SOURCE_DIR}/host/app/command.cpp
          ${CMAKE_SOURCE_DIR}/host/app/cmd_calibrate.cpp
  LIBS coopnav_calibration coopnav_sim_render opencv_imgcodecs
  LABELS interop TIMEOUT 400)
target_include_directories(test_calibrate_command PRIVATE ${CMAKE_SOURCE_DIR}/host/app)

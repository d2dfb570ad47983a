# The calibration workflow end to end with the built executable: calibrate ->
# camera_floor.calibration -> calibrate-floor -> coopnav run reading the file;
# calibrate-floor's handling of the file it edits; exit statuses.
coopnav_add_test(NAME test_calibration_workflow
  SOURCES ${CMAKE_CURRENT_LIST_DIR}/test_calibration_workflow.cpp
  LIBS coopnav_loop coopnav_calibration opencv_imgcodecs coopnav_warnings
  LABELS unit TIMEOUT 300)
add_dependencies(test_calibration_workflow coopnav)
target_compile_definitions(test_calibration_workflow PRIVATE COOPNAV_EXE="$<TARGET_FILE:coopnav>"
                                                             COOPNAV_CONFIG_DIR="${CMAKE_SOURCE_DIR}/config")

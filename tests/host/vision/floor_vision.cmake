# Floor-line vision: threshold, Hough, homography, line conversion.
# Images are rendered with the scene renderer (coopnav_sim_render).
coopnav_add_test(NAME test_floor_threshold
  SOURCES ${CMAKE_CURRENT_LIST_DIR}/test_floor_threshold.cpp
  LIBS coopnav_vision coopnav_sim_render coopnav_allocation_counter coopnav_warnings opencv_imgproc
  LABELS unit TIMEOUT 120)
coopnav_add_test(NAME test_floor_hough
  SOURCES ${CMAKE_CURRENT_LIST_DIR}/test_floor_hough.cpp
  LIBS coopnav_vision coopnav_sim_render coopnav_allocation_counter coopnav_warnings opencv_imgproc
  LABELS unit TIMEOUT 120)
coopnav_add_test(NAME test_floor_homography
  SOURCES ${CMAKE_CURRENT_LIST_DIR}/test_floor_homography.cpp
  LIBS coopnav_vision coopnav_warnings opencv_calib3d
  LABELS unit TIMEOUT 60)
coopnav_add_test(NAME test_floor_lines
  SOURCES ${CMAKE_CURRENT_LIST_DIR}/test_floor_lines.cpp
  LIBS coopnav_vision coopnav_sim_render coopnav_allocation_counter coopnav_warnings opencv_imgproc
  LABELS unit TIMEOUT 120)
coopnav_add_test(NAME test_floor_calibration
  SOURCES ${CMAKE_CURRENT_LIST_DIR}/test_floor_calibration.cpp
  LIBS coopnav_vision coopnav_sim_render coopnav_warnings
  LABELS unit TIMEOUT 120)
coopnav_add_test(NAME test_undistort_map
  SOURCES ${CMAKE_CURRENT_LIST_DIR}/test_undistort_map.cpp
  LIBS coopnav_vision coopnav_sim_render coopnav_allocation_counter coopnav_warnings opencv_imgproc opencv_calib3d
  LABELS unit TIMEOUT 120)
coopnav_add_test(NAME test_floor_observer_lens
  SOURCES ${CMAKE_CURRENT_LIST_DIR}/test_floor_observer_lens.cpp
  LIBS coopnav_loop coopnav_vision coopnav_estimation coopnav_sim_render coopnav_allocation_counter coopnav_warnings
  LABELS unit TIMEOUT 120)

# Floor-line vision: threshold, Hough, homography, line conversion (owner: vision).
# Images are rendered with the scene renderer, built on its own (see
# tests/host/sim/renderer.cmake, which defines the same target).
if(NOT TARGET coopnav_floor_renderer_for_tests)
  add_library(coopnav_floor_renderer_for_tests STATIC
    ${CMAKE_SOURCE_DIR}/host/sim/src/scene_renderer.cpp
    ${CMAKE_SOURCE_DIR}/host/sim/src/floor_renderer.cpp)
  target_include_directories(coopnav_floor_renderer_for_tests PUBLIC ${CMAKE_SOURCE_DIR}/host/sim/include)
  target_link_libraries(coopnav_floor_renderer_for_tests PUBLIC coopnav_common opencv_core opencv_imgproc
                        PRIVATE coopnav_warnings)
endif()
coopnav_add_test(NAME test_floor_threshold
  SOURCES ${CMAKE_CURRENT_LIST_DIR}/test_floor_threshold.cpp
  LIBS coopnav_vision coopnav_floor_renderer_for_tests coopnav_warnings opencv_imgproc
  LABELS unit TIMEOUT 120)
coopnav_add_test(NAME test_floor_hough
  SOURCES ${CMAKE_CURRENT_LIST_DIR}/test_floor_hough.cpp
  LIBS coopnav_vision coopnav_floor_renderer_for_tests coopnav_warnings opencv_imgproc
  LABELS unit TIMEOUT 120)
coopnav_add_test(NAME test_floor_homography
  SOURCES ${CMAKE_CURRENT_LIST_DIR}/test_floor_homography.cpp
  LIBS coopnav_vision coopnav_warnings opencv_calib3d
  LABELS unit TIMEOUT 60)
coopnav_add_test(NAME test_floor_lines
  SOURCES ${CMAKE_CURRENT_LIST_DIR}/test_floor_lines.cpp
  LIBS coopnav_vision coopnav_floor_renderer_for_tests coopnav_warnings opencv_imgproc
  LABELS unit TIMEOUT 120)
coopnav_add_test(NAME test_floor_calibration
  SOURCES ${CMAKE_CURRENT_LIST_DIR}/test_floor_calibration.cpp
  LIBS coopnav_vision coopnav_floor_renderer_for_tests coopnav_warnings
  LABELS unit TIMEOUT 120)

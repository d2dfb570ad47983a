# bench_hough: our Hough transform vs cv::HoughLines on the same rendered
# binary floor images at 160x120, 320x240 and 640x480 (ratio in one run), and
# the heap allocations during our detect() calls (malloc hook). Owner: vision.
if(NOT TARGET coopnav_floor_renderer_for_tests)
  add_library(coopnav_floor_renderer_for_tests STATIC
    ${CMAKE_SOURCE_DIR}/host/sim/src/scene_renderer.cpp
    ${CMAKE_SOURCE_DIR}/host/sim/src/floor_renderer.cpp)
  target_include_directories(coopnav_floor_renderer_for_tests PUBLIC ${CMAKE_SOURCE_DIR}/host/sim/include)
  target_link_libraries(coopnav_floor_renderer_for_tests PUBLIC coopnav_common opencv_core opencv_imgproc
                        PRIVATE coopnav_warnings)
endif()
coopnav_add_benchmark(NAME bench_hough
  SOURCES ${CMAKE_CURRENT_LIST_DIR}/hough_bench.cpp
  LIBS coopnav_vision coopnav_floor_renderer_for_tests opencv_imgproc)
target_include_directories(bench_hough PRIVATE ${CMAKE_SOURCE_DIR}/tests/host/vision)

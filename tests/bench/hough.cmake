# bench_hough: our Hough transform vs cv::HoughLines on the same rendered
# binary floor images at 160x120, 320x240 and 640x480 (ratio in one run), and
# the heap allocations during our detect() calls (tests/support allocation counter).
coopnav_add_benchmark(NAME bench_hough
  SOURCES ${CMAKE_CURRENT_LIST_DIR}/bench_hough.cpp
  LIBS coopnav_vision coopnav_sim_render coopnav_allocation_counter opencv_imgproc)
target_include_directories(bench_hough PRIVATE ${CMAKE_SOURCE_DIR}/tests/host/vision)

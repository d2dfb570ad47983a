# One full floor-frame step at 320x240 with 40 landmarks.
coopnav_add_benchmark(NAME bench_slam_frame
  SOURCES ${CMAKE_CURRENT_LIST_DIR}/bench_slam_frame.cpp
  LIBS coopnav_sim)
target_compile_definitions(bench_slam_frame PRIVATE COOPNAV_SCENARIO_DIR="${CMAKE_SOURCE_DIR}/tools/scenarios")

# bench_host_loop: the full host loop (run_mission, lock-step,
# one seed) at 160x120, 320x240 and 640x480 cameras — cycle execution time
# percentiles and the ratio to 160x120 — plus the floor step (FloorObserver)
# against cv::HoughLines and the marker step (RhombusDetector + P4P) alone.
coopnav_add_benchmark(NAME bench_host_loop
  SOURCES ${CMAKE_CURRENT_LIST_DIR}/bench_host_loop.cpp
  LIBS coopnav_sim coopnav_loop opencv_imgproc opencv_calib3d)
target_compile_definitions(bench_host_loop PRIVATE
  COOPNAV_SCENARIO_DIR="${CMAKE_SOURCE_DIR}/tools/scenarios"
  COOPNAV_CONFIG_DIR="${CMAKE_SOURCE_DIR}/config")

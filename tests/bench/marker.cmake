# Rhombus detector per-frame time at three resolutions vs an OpenCV contour pipeline.
coopnav_add_benchmark(NAME bench_marker_detector
  SOURCES ${CMAKE_CURRENT_LIST_DIR}/bench_marker_detector.cpp
  LIBS coopnav_vision coopnav_sim_render opencv_core opencv_imgproc)

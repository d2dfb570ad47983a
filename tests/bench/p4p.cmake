# Kamata's P4P vs cv::solvePnP(SOLVEPNP_IPPE).
coopnav_add_benchmark(NAME bench_p4p
  SOURCES ${CMAKE_CURRENT_LIST_DIR}/bench_p4p.cpp
  LIBS coopnav_pose opencv_core opencv_calib3d)

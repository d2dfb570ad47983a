# Estimation: motion model, line sensor model, the NEES band, EKF-SLAM.
coopnav_add_test(NAME test_estimation_models
  SOURCES ${CMAKE_CURRENT_LIST_DIR}/test_odometry_model.cpp ${CMAKE_CURRENT_LIST_DIR}/test_line_model.cpp
          ${CMAKE_CURRENT_LIST_DIR}/test_consistency.cpp
  LIBS coopnav_estimation
  LABELS unit TIMEOUT 60)
coopnav_add_test(NAME test_ekf_slam
  SOURCES ${CMAKE_CURRENT_LIST_DIR}/test_ekf_slam.cpp
  LIBS coopnav_estimation coopnav_allocation_counter
  LABELS unit TIMEOUT 120)

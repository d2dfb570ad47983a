# shared/ algorithms owned by the firmware: PI controller, rate limiter, CRC-32.
coopnav_add_test(NAME test_pi_controller SOURCES ${CMAKE_CURRENT_LIST_DIR}/test_pi_controller.cpp
  LIBS coopnav_shared TIMEOUT 60)
coopnav_add_test(NAME test_rate_limiter SOURCES ${CMAKE_CURRENT_LIST_DIR}/test_rate_limiter.cpp
  LIBS coopnav_shared TIMEOUT 60)
coopnav_add_test(NAME test_crc32 SOURCES ${CMAKE_CURRENT_LIST_DIR}/test_crc32.cpp
  LIBS coopnav_shared TIMEOUT 60)

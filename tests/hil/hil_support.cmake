# coopnav_hil_support: what every HIL test links (coopnav_add_hil_test does it):
# RAII vcan interfaces, child processes with timeouts, candump/cansend helpers.
add_library(coopnav_hil_support STATIC
  ${CMAKE_CURRENT_LIST_DIR}/support/child_process.cpp
  ${CMAKE_CURRENT_LIST_DIR}/support/vcan_interface.cpp
  ${CMAKE_CURRENT_LIST_DIR}/support/can_utils.cpp)
target_include_directories(coopnav_hil_support PUBLIC ${CMAKE_CURRENT_LIST_DIR}/support)
target_link_libraries(coopnav_hil_support PRIVATE coopnav_warnings)

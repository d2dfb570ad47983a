# coopnav_live: a mission's channels for the robotics tools (JSON messages,
# foxglove schemas), their feed thread to the MCAP recording (`--record`)
# and the live view (`--foxglove`: the Foxglove WebSocket server and the
# operator page, Boost.Beast from Debian's libboost-dev, header-only).
find_package(Boost 1.74 REQUIRED)
file(GLOB coopnav_live_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
# The operator page, embedded as a string (src/operator_page.html).
set(coopnav_live_page ${CMAKE_CURRENT_SOURCE_DIR}/src/operator_page.html)
set(coopnav_live_page_cpp ${CMAKE_CURRENT_BINARY_DIR}/operator_page.cpp)
add_custom_command(OUTPUT ${coopnav_live_page_cpp}
  COMMAND ${CMAKE_COMMAND} -DIN=${coopnav_live_page} -DOUT=${coopnav_live_page_cpp}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_page.cmake
  DEPENDS ${coopnav_live_page} ${CMAKE_CURRENT_SOURCE_DIR}/embed_page.cmake
  COMMENT "embedding the operator page")
add_library(coopnav_live STATIC ${coopnav_live_SOURCES} ${coopnav_live_page_cpp})
target_include_directories(coopnav_live PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(coopnav_live PUBLIC coopnav_loop coopnav_telemetry coopnav_pose coopnav_common coopnav_shared
                                   coopnav_navigation coopnav_ir coopnav_rt coopnav_vision coopnav_estimation
                                   opencv_core opencv_imgproc opencv_imgcodecs Threads::Threads
                                   PRIVATE Boost::headers coopnav_warnings)
coopnav_register_host_module(coopnav_live)

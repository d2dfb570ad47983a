# coopnav_loop: the host's real-time cycle (docs/mission.md, "One cycle") and
# what it is configured with. Sources in src/ are picked up
# automatically; public headers in include/coopnav/loop/.
file(GLOB coopnav_loop_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(coopnav_loop STATIC ${coopnav_loop_SOURCES})
target_include_directories(coopnav_loop PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(coopnav_loop PUBLIC coopnav_common coopnav_vision coopnav_calibration coopnav_estimation coopnav_pose coopnav_navigation coopnav_ir coopnav_rt coopnav_can coopnav_protocol coopnav_shared yaml-cpp opencv_core PRIVATE coopnav_warnings)
coopnav_register_host_module(coopnav_loop)

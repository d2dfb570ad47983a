# coopnav_sim_render: the software renderers (scene ray caster, floor, marker,
# calibration pattern, per-camera frame renderer).
file(GLOB coopnav_sim_render_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(coopnav_sim_render STATIC ${coopnav_sim_render_SOURCES})
target_include_directories(coopnav_sim_render PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(coopnav_sim_render PUBLIC coopnav_common coopnav_pose opencv_core opencv_imgproc
                                         PRIVATE coopnav_warnings)
coopnav_register_host_module(coopnav_sim_render)

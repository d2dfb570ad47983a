# coopnav_camera: V4L2 camera capture threads for `coopnav run` (real
# hardware): each fills a rt::FrameExchange in place. Sources in src/ are
# picked up automatically; public headers in include/coopnav/camera/.
file(GLOB coopnav_camera_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(coopnav_camera STATIC ${coopnav_camera_SOURCES})
target_include_directories(coopnav_camera PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(coopnav_camera PUBLIC coopnav_rt opencv_core opencv_videoio opencv_imgproc PRIVATE coopnav_warnings)
coopnav_register_host_module(coopnav_camera)

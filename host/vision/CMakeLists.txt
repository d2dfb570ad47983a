# coopnav_vision: the sources in src/ (picked up automatically); public headers in
# include/coopnav/vision/.
file(GLOB coopnav_vision_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(coopnav_vision STATIC ${coopnav_vision_SOURCES})
target_include_directories(coopnav_vision PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(coopnav_vision PUBLIC coopnav_common coopnav_shared opencv_core opencv_imgproc opencv_calib3d PRIVATE coopnav_warnings)
coopnav_register_host_module(coopnav_vision)

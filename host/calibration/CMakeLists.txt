# coopnav_calibration: the sources in src/ (picked up automatically); public headers in
# include/coopnav/calibration/.
file(GLOB coopnav_calibration_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(coopnav_calibration STATIC ${coopnav_calibration_SOURCES})
target_include_directories(coopnav_calibration PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(coopnav_calibration PUBLIC coopnav_common coopnav_vision opencv_core opencv_imgproc opencv_calib3d PRIVATE coopnav_warnings)
coopnav_register_host_module(coopnav_calibration)

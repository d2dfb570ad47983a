# coopnav_calibration: sources in src/ are picked up automatically; public headers in
# include/coopnav/calibration/.
file(GLOB coopnav_calibration_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
if(coopnav_calibration_SOURCES)
  add_library(coopnav_calibration STATIC ${coopnav_calibration_SOURCES})
  target_include_directories(coopnav_calibration PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
  target_link_libraries(coopnav_calibration PUBLIC coopnav_common coopnav_vision opencv_core opencv_imgproc opencv_calib3d opencv_imgcodecs PRIVATE coopnav_warnings)
else()  # headers only, so far
  add_library(coopnav_calibration INTERFACE)
  target_include_directories(coopnav_calibration INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
  target_link_libraries(coopnav_calibration INTERFACE coopnav_common coopnav_vision opencv_core opencv_imgproc opencv_calib3d opencv_imgcodecs)
endif()
coopnav_register_host_module(coopnav_calibration)

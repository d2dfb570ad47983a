# coopnav_telemetry: the sources in src/ (picked up automatically); public headers in
# include/coopnav/telemetry/.
file(GLOB coopnav_telemetry_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(coopnav_telemetry STATIC ${coopnav_telemetry_SOURCES})
target_include_directories(coopnav_telemetry PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(coopnav_telemetry PUBLIC coopnav_common coopnav_estimation opencv_core opencv_imgproc opencv_imgcodecs
                      PRIVATE coopnav_shared zstd::libzstd_shared coopnav_warnings)
coopnav_register_host_module(coopnav_telemetry)

# coopnav_sim: the sources in src/ (picked up automatically); public headers in
# include/coopnav/sim/.
file(GLOB coopnav_sim_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(coopnav_sim STATIC ${coopnav_sim_SOURCES})
target_include_directories(coopnav_sim PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(coopnav_sim PUBLIC coopnav_common coopnav_vision coopnav_estimation coopnav_navigation coopnav_pose coopnav_telemetry coopnav_ir coopnav_can coopnav_firmware_core coopnav_firmware_plant coopnav_firmware_fake coopnav_protocol coopnav_loop coopnav_runner yaml-cpp opencv_core opencv_imgproc opencv_imgcodecs PRIVATE coopnav_warnings)
coopnav_register_host_module(coopnav_sim)

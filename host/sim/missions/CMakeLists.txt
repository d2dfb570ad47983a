# coopnav_sim: the simulator's runs: a mission in the world (coopnav sim), the
# twin on real interfaces (coopnav twin), the SLAM experiment (coopnav slam).
file(GLOB coopnav_sim_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(coopnav_sim STATIC ${coopnav_sim_SOURCES})
target_include_directories(coopnav_sim PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(coopnav_sim PUBLIC coopnav_sim_world coopnav_sim_scenario coopnav_runner
                                  coopnav_loop coopnav_rt coopnav_telemetry coopnav_vision coopnav_estimation
                                  coopnav_navigation coopnav_ir coopnav_can coopnav_protocol coopnav_common opencv_core
                                  PRIVATE coopnav_warnings)
coopnav_register_host_module(coopnav_sim)

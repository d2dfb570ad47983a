# coopnav_sim_world: the simulated world stepped in 1 ms ticks: robot and
# humanoid plants, the firmware board cores on an in-process bus, the IRTrans
# server, the bridge of that bus to a real CAN interface.
file(GLOB coopnav_sim_world_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(coopnav_sim_world STATIC ${coopnav_sim_world_SOURCES})
target_include_directories(coopnav_sim_world PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(coopnav_sim_world PUBLIC coopnav_sim_scenario coopnav_sim_render coopnav_common
                                        coopnav_estimation coopnav_ir coopnav_can coopnav_shared
                                        coopnav_firmware_core coopnav_firmware_plant coopnav_firmware_fake
                                        opencv_core PRIVATE coopnav_warnings)
coopnav_register_host_module(coopnav_sim_world)

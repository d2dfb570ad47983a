# coopnav_live: a mission's channels for the robotics tools (JSON messages,
# foxglove schemas) and their MCAP recorder (`--record FILE.mcap`).
file(GLOB coopnav_live_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(coopnav_live STATIC ${coopnav_live_SOURCES})
target_include_directories(coopnav_live PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(coopnav_live PUBLIC coopnav_loop coopnav_telemetry coopnav_pose coopnav_common coopnav_shared
                                   coopnav_navigation coopnav_ir Threads::Threads PRIVATE coopnav_warnings)
coopnav_register_host_module(coopnav_live)

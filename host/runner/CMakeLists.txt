# coopnav_runner: the one assembly of the host loop for `coopnav run` and
# `coopnav sim` (mission_runner.hpp), trajectory.csv and summary.json.
file(GLOB coopnav_runner_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(coopnav_runner STATIC ${coopnav_runner_SOURCES})
target_include_directories(coopnav_runner PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(coopnav_runner PUBLIC coopnav_loop coopnav_camera coopnav_ir coopnav_rt coopnav_telemetry coopnav_common coopnav_shared PRIVATE coopnav_warnings)
coopnav_register_host_module(coopnav_runner)

# coopnav_navigation: the humanoid's heuristic navigator (§4.6), the wheeled
# robot's follower (§4.7) and polar position controller (§1.4.1).
file(GLOB coopnav_navigation_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(coopnav_navigation STATIC ${coopnav_navigation_SOURCES})
target_include_directories(coopnav_navigation PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(coopnav_navigation PUBLIC coopnav_common coopnav_estimation coopnav_ir coopnav_shared PRIVATE coopnav_warnings)
coopnav_register_host_module(coopnav_navigation)

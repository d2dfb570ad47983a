# coopnav_rt: the real-time executive (deadlines, RT set-up, cycle timing).
file(GLOB coopnav_rt_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(coopnav_rt STATIC ${coopnav_rt_SOURCES})
target_include_directories(coopnav_rt PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(coopnav_rt PUBLIC coopnav_shared PRIVATE coopnav_warnings)
coopnav_register_host_module(coopnav_rt)

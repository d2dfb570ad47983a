# coopnav_rt: the real-time executive (deadlines, RT set-up, cycle timing, the frame exchange).
file(GLOB coopnav_rt_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(coopnav_rt STATIC ${coopnav_rt_SOURCES})
target_include_directories(coopnav_rt PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(coopnav_rt PUBLIC opencv_core PRIVATE coopnav_warnings)
coopnav_register_host_module(coopnav_rt)

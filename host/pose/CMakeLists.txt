# coopnav_pose: the sources in src/ (picked up automatically); public headers in
# include/coopnav/pose/.
file(GLOB coopnav_pose_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(coopnav_pose STATIC ${coopnav_pose_SOURCES})
target_include_directories(coopnav_pose PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(coopnav_pose PUBLIC coopnav_common PRIVATE coopnav_warnings)
coopnav_register_host_module(coopnav_pose)

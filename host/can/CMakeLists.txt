# coopnav_can: the sources in src/ (picked up automatically); public headers in
# include/coopnav/can/.
file(GLOB coopnav_can_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(coopnav_can STATIC ${coopnav_can_SOURCES})
target_include_directories(coopnav_can PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(coopnav_can PUBLIC coopnav_shared coopnav_protocol PRIVATE coopnav_common coopnav_warnings)
coopnav_register_host_module(coopnav_can)

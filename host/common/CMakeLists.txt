# coopnav_common: small host-side helpers every module uses (angles, the camera model).
file(GLOB COOPNAV_COMMON_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(coopnav_common STATIC ${COOPNAV_COMMON_SOURCES})
target_include_directories(coopnav_common PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(coopnav_common PUBLIC Eigen3::Eigen yaml-cpp PRIVATE coopnav_warnings)
coopnav_register_host_module(coopnav_common)

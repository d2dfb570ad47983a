# coopnav_can: sources in src/ are picked up automatically; public headers in
# include/coopnav/can/.
file(GLOB coopnav_can_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
if(coopnav_can_SOURCES)
  add_library(coopnav_can STATIC ${coopnav_can_SOURCES})
  target_include_directories(coopnav_can PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
  target_link_libraries(coopnav_can PUBLIC coopnav_shared coopnav_protocol PRIVATE coopnav_common coopnav_warnings)
else()  # headers only, so far
  add_library(coopnav_can INTERFACE)
  target_include_directories(coopnav_can INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
  target_link_libraries(coopnav_can INTERFACE coopnav_shared coopnav_protocol)
endif()
coopnav_register_host_module(coopnav_can)

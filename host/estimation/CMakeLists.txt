# coopnav_estimation: sources in src/ are picked up automatically; public headers in
# include/coopnav/estimation/.
file(GLOB coopnav_estimation_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
if(coopnav_estimation_SOURCES)
  add_library(coopnav_estimation STATIC ${coopnav_estimation_SOURCES})
  target_include_directories(coopnav_estimation PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
  target_link_libraries(coopnav_estimation PUBLIC coopnav_common PRIVATE coopnav_warnings)
else()  # headers only, so far
  add_library(coopnav_estimation INTERFACE)
  target_include_directories(coopnav_estimation INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
  target_link_libraries(coopnav_estimation INTERFACE coopnav_common)
endif()
coopnav_register_host_module(coopnav_estimation)

# coopnav_shared: code that compiles for the MCU and the host alike.
# No heap, no exceptions, no RTTI, no iostream. Sources in src/ are picked up
# automatically; headers live in include/coopnav/shared/.
file(GLOB COOPNAV_SHARED_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(coopnav_shared STATIC ${COOPNAV_SHARED_SOURCES} ${CMAKE_CURRENT_SOURCE_DIR}/src/empty.cpp)
target_include_directories(coopnav_shared PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(coopnav_shared PRIVATE coopnav_freestanding)

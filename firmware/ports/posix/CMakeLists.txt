# POSIX port (host builds): the real board cores on SocketCAN or the
# in-process bus, driven by the plant models, ticking on CLOCK_MONOTONIC
# absolute deadlines. coopnav_board_posix is the reusable part (options,
# tick source, watchdog, runner); coopnav-board is the executable.
file(GLOB COOPNAV_BOARD_POSIX_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
list(FILTER COOPNAV_BOARD_POSIX_SOURCES EXCLUDE REGEX ".*/main\\.cpp$")
add_library(coopnav_board_posix STATIC ${COOPNAV_BOARD_POSIX_SOURCES})
target_include_directories(coopnav_board_posix PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(coopnav_board_posix
  PUBLIC coopnav_firmware_core coopnav_firmware_plant coopnav_firmware_hal coopnav_can coopnav_shared
  PRIVATE coopnav_warnings)

add_executable(coopnav-board ${CMAKE_CURRENT_SOURCE_DIR}/src/main.cpp)
target_link_libraries(coopnav-board PRIVATE coopnav_board_posix coopnav_warnings)

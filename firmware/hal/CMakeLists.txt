# coopnav_firmware_hal: the hardware abstraction the board cores are written
# against (header-only interfaces). Implemented by ports/stm32f1 (registers),
# ports/posix (plant model) and fake/ (unit tests, simulator).
add_library(coopnav_firmware_hal INTERFACE)
target_include_directories(coopnav_firmware_hal INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(coopnav_firmware_hal INTERFACE coopnav_shared)

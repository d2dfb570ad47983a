# coopnav_firmware_plant (host only): the physical models the POSIX port and
# the unit tests drive the real board cores against — DC motor with gearbox,
# quadrature encoder, hobby servo — and HAL implementations backed by them.
file(GLOB COOPNAV_FIRMWARE_PLANT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(coopnav_firmware_plant STATIC ${COOPNAV_FIRMWARE_PLANT_SOURCES})
target_include_directories(coopnav_firmware_plant PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(coopnav_firmware_plant PUBLIC coopnav_firmware_hal PRIVATE coopnav_warnings)

# coopnav_firmware_fake: first-class in-memory implementations of the HAL
# (CAN port with queues, motor driver, encoder counter, servos, watchdog,
# configuration store) for unit tests and for the simulator, which steps the
# board cores in-process. No heap, no exceptions thrown; host builds only.
file(GLOB COOPNAV_FIRMWARE_FAKE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(coopnav_firmware_fake STATIC ${COOPNAV_FIRMWARE_FAKE_SOURCES})
target_include_directories(coopnav_firmware_fake PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
# Built with RTTI (coopnav_warnings, not coopnav_freestanding) so the sanitizer
# build can check virtual calls on it; it never runs on the MCU.
target_link_libraries(coopnav_firmware_fake PUBLIC coopnav_firmware_hal coopnav_shared PRIVATE coopnav_warnings)

# coopnav_firmware_core: the portable board cores (wheel, pan-tilt) and their
# algorithms. Compiles for the STM32 and the host alike: no heap, no
# exceptions, no RTTI, no iostream.
file(GLOB COOPNAV_FIRMWARE_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(coopnav_firmware_core STATIC ${COOPNAV_FIRMWARE_CORE_SOURCES})
target_include_directories(coopnav_firmware_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(coopnav_firmware_core
  PUBLIC coopnav_firmware_hal coopnav_shared coopnav_protocol
  PRIVATE coopnav_freestanding)

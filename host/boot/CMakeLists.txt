# coopnav_boot: the host side of the bootloader protocol (discovery, update,
# configuration) on any CanPort, and application image files (ELF or binary)
# with the checks made before anything is erased.
file(GLOB COOPNAV_BOOT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(coopnav_boot STATIC ${COOPNAV_BOOT_SOURCES})
target_include_directories(coopnav_boot PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(coopnav_boot PUBLIC coopnav_shared coopnav_protocol PRIVATE coopnav_warnings)
coopnav_register_host_module(coopnav_boot)

# coopnav_bootloader_core: the platform-independent bootloader (start-up
# decision, update protocol, application check) against the Flash interface.
# Compiles for the STM32 and the host alike: no heap, no exceptions, no RTTI.
# posix/: the bootloader as a process on SocketCAN with a file-backed flash;
# stm32f1/: the 8 KiB bootloader images of the boards.
file(GLOB COOPNAV_BOOTLOADER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(coopnav_bootloader_core STATIC ${COOPNAV_BOOTLOADER_SOURCES})
target_include_directories(coopnav_bootloader_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(coopnav_bootloader_core
  PUBLIC coopnav_shared coopnav_protocol
  PRIVATE coopnav_freestanding)
if(CMAKE_CROSSCOMPILING)
  coopnav_add_present_subdirectories(stm32f1)
elseif(COOPNAV_BUILD_HOST)
  coopnav_add_present_subdirectories(posix)
endif()

# The POSIX bootloader: coopnav-bootloader runs the real bootloader core as a
# process on SocketCAN with a file-backed flash and configuration page; its
# "boot" runs the native board core named by the image's identity in the same
# process (an x86 host cannot execute the ARM image). docs/firmware.md.
add_library(coopnav_bootloader_posix STATIC
  ${CMAKE_CURRENT_SOURCE_DIR}/src/file_flash.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/file_config_store.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/posix_bootloader.cpp)
target_include_directories(coopnav_bootloader_posix PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(coopnav_bootloader_posix
  PUBLIC coopnav_bootloader_core coopnav_board_posix coopnav_firmware_core coopnav_firmware_hal coopnav_shared coopnav_can
  PRIVATE coopnav_warnings)
add_executable(coopnav-bootloader ${CMAKE_CURRENT_SOURCE_DIR}/src/main.cpp)
target_link_libraries(coopnav-bootloader PRIVATE coopnav_bootloader_posix coopnav_warnings)

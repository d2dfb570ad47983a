# Bootloader core and host client (docs/firmware.md, "Bootloader").
coopnav_add_test(NAME test_fw_bootloader SOURCES ${CMAKE_CURRENT_LIST_DIR}/test_bootloader.cpp
  LIBS coopnav_bootloader_core coopnav_boot TIMEOUT 300)
coopnav_add_test(NAME test_boot_app_image SOURCES ${CMAKE_CURRENT_LIST_DIR}/test_app_image.cpp
  LIBS coopnav_bootloader_core coopnav_boot TIMEOUT 60)
coopnav_add_test(NAME test_fw_board_service SOURCES ${CMAKE_CURRENT_LIST_DIR}/test_board_service.cpp
  LIBS coopnav_firmware_core coopnav_firmware_fake TIMEOUT 60)
coopnav_add_test(NAME test_fw_posix_bootloader SOURCES ${CMAKE_CURRENT_LIST_DIR}/test_posix_bootloader.cpp
  LIBS coopnav_bootloader_posix coopnav_boot TIMEOUT 120)

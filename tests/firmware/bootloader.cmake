# Bootloader core and host client (docs/firmware.md, "Bootloader").
coopnav_add_test(NAME test_fw_bootloader SOURCES ${CMAKE_CURRENT_LIST_DIR}/test_bootloader.cpp
  LIBS coopnav_bootloader_core coopnav_boot TIMEOUT 300)

# HIL: the bootloader as a process on vcan (coopnav-bootloader, file-backed
# flash) updated by the real `coopnav flash`, listed by `coopnav boards`,
# configured by `coopnav board-config`, and cut by SIGKILL during updates.
# Label release-only (as hil_run): about 5 minutes in the emulated VM.
coopnav_add_hil_test(NAME hil_boot
  SOURCES ${CMAKE_CURRENT_LIST_DIR}/test_boot_hil.cpp
  LIBS coopnav_can coopnav_protocol coopnav_bootloader_core DEPENDS coopnav coopnav-bootloader TIMEOUT 1500
  LABELS release-only)
target_include_directories(hil_boot PRIVATE ${CMAKE_SOURCE_DIR}/tests/firmware)
target_compile_definitions(hil_boot PRIVATE
  COOPNAV_EXE="$<TARGET_FILE:coopnav>"
  COOPNAV_BOOTLOADER_EXE="$<TARGET_FILE:coopnav-bootloader>")

# The STM32F103 images: built with the ARM toolchain into a sub-folder of this
# build and checked (fits flash/RAM after the bootloader reservation, no heap,
# vector table after the bootloader). Skipped when the toolchain is absent.
find_program(COOPNAV_ARM_GXX arm-none-eabi-g++)
if(COOPNAV_ARM_GXX)
  add_test(NAME test_fw_arm_images
           COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_SOURCE_DIR} -DBUILD_DIR=${CMAKE_BINARY_DIR}/firmware-arm-check
                   -P ${CMAKE_CURRENT_LIST_DIR}/scripts/check_arm_images.cmake)
  set_tests_properties(test_fw_arm_images PROPERTIES LABELS "unit;firmware-arm" TIMEOUT 600)
endif()

# The image check itself must be able to fail: a map naming malloc, and an
# image larger than its flash area, are both rejected with their message.
set(_fw_check_image ${CMAKE_SOURCE_DIR}/firmware/ports/stm32f1/cmake/check_image.cmake)
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/heap.map " .text.malloc  0x08004000  0x10 libc_nano.a(lib_a-nano-mallocr.o)\n    0x08004000    malloc\n")
find_program(COOPNAV_HOST_SIZE size)
add_test(NAME test_fw_image_check_rejects_heap
         COMMAND ${CMAKE_COMMAND} -DELF=$<TARGET_FILE:test_fw_encoder> -DMAP=${CMAKE_CURRENT_BINARY_DIR}/heap.map
                 -DSIZE=${COOPNAV_HOST_SIZE} -DFLASH_BYTES=100000000 -DRAM_BYTES=100000000 -DSTACK_BYTES=0
                 -P ${_fw_check_image})
add_test(NAME test_fw_image_check_rejects_oversize
         COMMAND ${CMAKE_COMMAND} -DELF=$<TARGET_FILE:test_fw_encoder> -DMAP=${CMAKE_CURRENT_BINARY_DIR}/empty.map
                 -DSIZE=${COOPNAV_HOST_SIZE} -DFLASH_BYTES=1024 -DRAM_BYTES=100000000 -DSTACK_BYTES=0
                 -P ${_fw_check_image})
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/empty.map "")
set_tests_properties(test_fw_image_check_rejects_heap PROPERTIES LABELS unit TIMEOUT 30
                     PASS_REGULAR_EXPRESSION "'malloc' is in the link map")
set_tests_properties(test_fw_image_check_rejects_oversize PROPERTIES LABELS unit TIMEOUT 30
                     PASS_REGULAR_EXPRESSION "application area has[ \t\r\n]+1024 B")

# tools/flash: the exact openocd command of --dry-run, and refusals.
add_test(NAME test_fw_flash_tool
         COMMAND ${CMAKE_CURRENT_LIST_DIR}/scripts/test_flash_tool.sh ${CMAKE_SOURCE_DIR}
                 ${CMAKE_CURRENT_BINARY_DIR}/flash_tool $<TARGET_FILE:test_fw_encoder>)
set_tests_properties(test_fw_flash_tool PROPERTIES LABELS unit TIMEOUT 30)

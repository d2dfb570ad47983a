# STM32F103 bootloader images (cross build): one per node (the node id and
# board type are the hardware's; the application's configuration may not
# change them for the bootloader), linked at 0x0800 0000 in 8 KiB. The build
# prints text/data/bss and fails above 8 KiB of flash or when malloc is linked.
set(COOPNAV_BOOT_LDSCRIPT ${CMAKE_CURRENT_SOURCE_DIR}/linker/stm32f103x8_boot.ld)
set(STM32_PORT ${CMAKE_SOURCE_DIR}/firmware/ports/stm32f1)
function(coopnav_stm32_bootloader name node board_type)
  add_executable(${name} ${CMAKE_CURRENT_SOURCE_DIR}/src/boot_main.cpp ${CMAKE_CURRENT_SOURCE_DIR}/src/stm32_flash.cpp
                         ${STM32_PORT}/src/bxcan.cpp ${STM32_PORT}/src/clock.cpp)
  set_target_properties(${name} PROPERTIES SUFFIX ".elf")
  target_include_directories(${name} PRIVATE ${STM32_PORT}/src)
  target_compile_definitions(${name} PRIVATE COOPNAV_BOOT_NODE_ID=${node} COOPNAV_BOOT_BOARD_TYPE=${board_type})
  target_link_libraries(${name} PRIVATE coopnav_bootloader_core coopnav_shared coopnav_freestanding)
  target_link_options(${name} PRIVATE -T${COOPNAV_BOOT_LDSCRIPT} -Wl,-Map=${CMAKE_CURRENT_BINARY_DIR}/${name}.map
                      -Wl,--print-memory-usage)
  set_target_properties(${name} PROPERTIES LINK_DEPENDS ${COOPNAV_BOOT_LDSCRIPT})
  add_custom_command(TARGET ${name} POST_BUILD
    COMMAND ${CMAKE_OBJCOPY} -O binary $<TARGET_FILE:${name}> ${CMAKE_CURRENT_BINARY_DIR}/${name}.bin
    COMMAND ${CMAKE_SIZE} --format=berkeley $<TARGET_FILE:${name}>
    COMMAND ${CMAKE_COMMAND} -DELF=$<TARGET_FILE:${name}> -DMAP=${CMAKE_CURRENT_BINARY_DIR}/${name}.map
            -DSIZE=${CMAKE_SIZE} -DFLASH_BYTES=8192 -DRAM_BYTES=20464 -DSTACK_BYTES=1024
            -P ${STM32_PORT}/cmake/check_image.cmake
    BYPRODUCTS ${CMAKE_CURRENT_BINARY_DIR}/${name}.bin
    COMMENT "${name}: .bin, size (8 KiB) and heap check"
    VERBATIM)
endfunction()
coopnav_stm32_bootloader(coopnav_bootloader_wheel_l_stm32 1 1)
coopnav_stm32_bootloader(coopnav_bootloader_wheel_r_stm32 2 1)
coopnav_stm32_bootloader(coopnav_bootloader_pan_tilt_stm32 3 2)

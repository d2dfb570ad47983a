# STM32F103 port (cross build only): two images, wheel (nodes 1/2) and
# pan-tilt (node 3), each an .elf plus .bin and .hex, linked at 0x0800 2000
# after the 8 KiB bootloader reservation (linker/stm32f103x8_app.ld).
# Every build prints text/data/bss and fails when an image does not fit its
# 54 KiB application area (metadata and config pages excluded) or 20 KiB RAM,
# or links malloc/_sbrk. Each image carries an AppIdentity record with the
# first 8 hex digits of the git commit it was configured from.
set(COOPNAV_STM32_LDSCRIPT ${CMAKE_CURRENT_SOURCE_DIR}/linker/stm32f103x8_app.ld)
set(COOPNAV_STM32_FLASH_BYTES 55296)  # 54 KiB: the application area minus the metadata and config pages
set(COOPNAV_STM32_RAM_BYTES 20464)    # 20 KiB minus the bootloader's 16-byte RAM flag
set(COOPNAV_STM32_STACK_BYTES 2048)    # _stack_size in the linker script

file(GLOB COOPNAV_STM32_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(coopnav_stm32f1 STATIC ${COOPNAV_STM32_SOURCES})
target_include_directories(coopnav_stm32f1 PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(coopnav_stm32f1 PUBLIC coopnav_firmware_core coopnav_firmware_hal coopnav_shared PRIVATE coopnav_freestanding)

execute_process(COMMAND git -C ${CMAKE_SOURCE_DIR} rev-parse --short=8 HEAD OUTPUT_VARIABLE COOPNAV_GIT_SHORT
                RESULT_VARIABLE git_rc OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(NOT git_rc EQUAL 0 OR NOT COOPNAV_GIT_SHORT MATCHES "^[0-9a-f]+$")
  set(COOPNAV_GIT_SHORT 0)
endif()
function(coopnav_stm32_image name main_source)
  add_executable(${name} ${main_source})
  target_compile_definitions(${name} PRIVATE COOPNAV_GIT_HASH32=0x${COOPNAV_GIT_SHORT}u)
  set_target_properties(${name} PROPERTIES SUFFIX ".elf")
  target_link_libraries(${name} PRIVATE coopnav_stm32f1 coopnav_firmware_core coopnav_shared coopnav_freestanding)
  target_link_options(${name} PRIVATE -T${COOPNAV_STM32_LDSCRIPT} -Wl,-Map=${CMAKE_CURRENT_BINARY_DIR}/${name}.map
                      -Wl,--print-memory-usage)
  set_target_properties(${name} PROPERTIES LINK_DEPENDS ${COOPNAV_STM32_LDSCRIPT})
  add_custom_command(TARGET ${name} POST_BUILD
    COMMAND ${CMAKE_OBJCOPY} -O binary $<TARGET_FILE:${name}> ${CMAKE_CURRENT_BINARY_DIR}/${name}.bin
    COMMAND ${CMAKE_OBJCOPY} -O ihex $<TARGET_FILE:${name}> ${CMAKE_CURRENT_BINARY_DIR}/${name}.hex
    COMMAND ${CMAKE_SIZE} --format=berkeley $<TARGET_FILE:${name}>
    COMMAND ${CMAKE_COMMAND} -DELF=$<TARGET_FILE:${name}> -DMAP=${CMAKE_CURRENT_BINARY_DIR}/${name}.map
            -DSIZE=${CMAKE_SIZE} -DFLASH_BYTES=${COOPNAV_STM32_FLASH_BYTES} -DRAM_BYTES=${COOPNAV_STM32_RAM_BYTES}
            -DSTACK_BYTES=${COOPNAV_STM32_STACK_BYTES} -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/check_image.cmake
    BYPRODUCTS ${CMAKE_CURRENT_BINARY_DIR}/${name}.bin ${CMAKE_CURRENT_BINARY_DIR}/${name}.hex
    COMMENT "${name}: .bin, .hex, size and heap check"
    VERBATIM)
endfunction()

coopnav_stm32_image(coopnav_wheel_board_stm32 ${CMAKE_CURRENT_SOURCE_DIR}/app/main_wheel.cpp)
coopnav_stm32_image(coopnav_pan_tilt_board_stm32 ${CMAKE_CURRENT_SOURCE_DIR}/app/main_pan_tilt.cpp)

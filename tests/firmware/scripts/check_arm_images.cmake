# cmake -DSOURCE_DIR=<repo> -DBUILD_DIR=<dir> -P check_arm_images.cmake
#
# The ARM firmware as a test of the host build: configures and builds the
# STM32F103 images with cmake/toolchain-arm-none-eabi.cmake (as the
# firmware-arm preset does), which itself fails on an image that does not fit
# or links a heap; then checks independently that
#   - .elf, .bin and .hex exist for both boards,
#   - the vector table sits at 0x08002000 (the 8 KiB bootloader region is free),
#   - no malloc/_sbrk symbol is defined in the images.
foreach(var SOURCE_DIR BUILD_DIR)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "${var} not set")
  endif()
endforeach()

execute_process(
  COMMAND ${CMAKE_COMMAND} -S ${SOURCE_DIR} -B ${BUILD_DIR} -G Ninja
          -DCMAKE_TOOLCHAIN_FILE=${SOURCE_DIR}/cmake/toolchain-arm-none-eabi.cmake
          -DCMAKE_BUILD_TYPE=MinSizeRel -DCOOPNAV_BUILD_HOST=OFF
  RESULT_VARIABLE rc OUTPUT_QUIET)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "configuring the ARM build failed")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} --build ${BUILD_DIR} --target coopnav_wheel_board_stm32 coopnav_pan_tilt_board_stm32
                        coopnav_bootloader_wheel_l_stm32 coopnav_bootloader_wheel_r_stm32 coopnav_bootloader_pan_tilt_stm32
                RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "building the ARM images failed (or an image does not fit / links a heap)")
endif()

set(dir ${BUILD_DIR}/firmware/ports/stm32f1)
foreach(board wheel pan_tilt)
  set(image ${dir}/coopnav_${board}_board_stm32)
  foreach(ext elf bin hex map)
    if(NOT EXISTS ${image}.${ext})
      message(FATAL_ERROR "missing ${image}.${ext}")
    endif()
  endforeach()
  execute_process(COMMAND arm-none-eabi-nm ${image}.elf OUTPUT_VARIABLE symbols RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "arm-none-eabi-nm failed on ${image}.elf")
  endif()
  if(NOT symbols MATCHES "08002000 [RrDd] vector_table")
    message(FATAL_ERROR "${board}: vector_table is not at 0x08002000 (after the bootloader region)")
  endif()
  foreach(symbol malloc _sbrk _malloc_r free)
    if(symbols MATCHES "[0-9a-f]+ [TtWw] ${symbol}\n")
      message(FATAL_ERROR "${board}: ${symbol} is linked in: the firmware must not use a heap")
    endif()
  endforeach()
  file(SIZE ${image}.bin bin_bytes)
  message(STATUS "${board}: ${bin_bytes} B image, vector table at 0x08002000, no heap")
endforeach()

# The bootloaders: 8 KiB at 0x08000000 (the build's image check fails above that).
set(dir ${BUILD_DIR}/firmware/bootloader/stm32f1)
foreach(node wheel_l wheel_r pan_tilt)
  set(image ${dir}/coopnav_bootloader_${node}_stm32)
  execute_process(COMMAND arm-none-eabi-nm ${image}.elf OUTPUT_VARIABLE symbols RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "arm-none-eabi-nm failed on ${image}.elf")
  endif()
  if(NOT symbols MATCHES "08000000 [RrDd] boot_vector_table")
    message(FATAL_ERROR "bootloader ${node}: boot_vector_table is not at 0x08000000")
  endif()
  file(SIZE ${image}.bin bin_bytes)
  if(bin_bytes GREATER 8192)
    message(FATAL_ERROR "bootloader ${node}: ${bin_bytes} B, more than its 8 KiB")
  endif()
  message(STATUS "bootloader ${node}: ${bin_bytes} B of 8192, vector table at 0x08000000")
endforeach()

# cmake -DELF=<image.elf> -DMAP=<image.map> -DSIZE=<arm-none-eabi-size>
#       -DFLASH_BYTES=<n> -DRAM_BYTES=<n> -DSTACK_BYTES=<n> -P check_image.cmake
#
# Prints text/data/bss of a board image and fails when
#   - text + data exceed the application flash (56 KiB area minus the 1 KiB
#     configuration page = FLASH_BYTES), or
#   - data + bss + the stack reserve exceed RAM_BYTES, or
#   - the link map names malloc, free, _sbrk or _sbrk_r (there must be no heap).
foreach(var ELF MAP SIZE FLASH_BYTES RAM_BYTES STACK_BYTES)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "check_image.cmake: ${var} not set")
  endif()
endforeach()

execute_process(COMMAND ${SIZE} -A -d ${ELF} OUTPUT_VARIABLE sections RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "check_image.cmake: ${SIZE} failed on ${ELF}")
endif()
set(text 0)
set(data 0)
set(bss 0)
string(REPLACE "\n" ";" lines "${sections}")
foreach(line IN LISTS lines)
  if(line MATCHES "^\\.(isr_vector|text|ARM\\.exidx|init_array)[ \t]+([0-9]+)")
    math(EXPR text "${text} + ${CMAKE_MATCH_2}")
  elseif(line MATCHES "^\\.data[ \t]+([0-9]+)")
    math(EXPR data "${data} + ${CMAKE_MATCH_1}")
  elseif(line MATCHES "^\\.bss[ \t]+([0-9]+)")
    math(EXPR bss "${bss} + ${CMAKE_MATCH_1}")
  endif()
endforeach()
math(EXPR flash_used "${text} + ${data}")
math(EXPR ram_used "${data} + ${bss} + ${STACK_BYTES}")
get_filename_component(name ${ELF} NAME_WE)
message(STATUS "${name}: text ${text} B, data ${data} B, bss ${bss} B; "
               "flash ${flash_used}/${FLASH_BYTES} B, RAM ${ram_used}/${RAM_BYTES} B (incl. ${STACK_BYTES} B stack)")
if(flash_used GREATER FLASH_BYTES)
  message(FATAL_ERROR "${name}: image needs ${flash_used} B of flash, the application area has ${FLASH_BYTES} B")
endif()
if(ram_used GREATER RAM_BYTES)
  message(FATAL_ERROR "${name}: needs ${ram_used} B of RAM, the part has ${RAM_BYTES} B")
endif()

file(READ ${MAP} map)
foreach(symbol malloc free _sbrk _sbrk_r _malloc_r)
  if(map MATCHES "[ \t\n(]${symbol}[ \t\n)]")
    message(FATAL_ERROR "${name}: '${symbol}' is in the link map (${MAP}): the firmware must not use a heap")
  endif()
endforeach()
message(STATUS "${name}: no malloc/free/_sbrk in the link map")

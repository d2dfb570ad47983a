# Board firmware: control-tick execution time on the POSIX port, step settling.
if(TARGET coopnav_board_posix)
  coopnav_add_benchmark(NAME bench_fw_control_tick SOURCES ${CMAKE_CURRENT_LIST_DIR}/bench_firmware_tick.cpp
    LIBS coopnav_board_posix coopnav_can)
endif()

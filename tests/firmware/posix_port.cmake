# POSIX port of the board firmware (host builds only).
if(TARGET coopnav_board_posix)
  coopnav_add_test(NAME test_fw_posix_port SOURCES ${CMAKE_CURRENT_LIST_DIR}/test_posix_port.cpp
    LIBS coopnav_board_posix coopnav_can TIMEOUT 60)
endif()

# HIL tests of the board firmware on vcan: real coopnav-board processes (POSIX
# port), a host-side client, candump recording each session (artifacts in
# <build>/hil-artifacts, or in the test output when run inside the VM).
coopnav_add_hil_test(NAME hil_firmware_boards
  SOURCES ${CMAKE_CURRENT_LIST_DIR}/test_firmware_boards_hil.cpp ${CMAKE_CURRENT_LIST_DIR}/firmware_session.cpp
  LIBS coopnav_can coopnav_protocol DEPENDS coopnav-board TIMEOUT 240 PROCESSORS 2)
file(MAKE_DIRECTORY ${CMAKE_BINARY_DIR}/hil-artifacts)
target_compile_definitions(hil_firmware_boards PRIVATE
  COOPNAV_BOARD_EXE="$<TARGET_FILE:coopnav-board>"
  COOPNAV_HIL_ARTIFACT_DIR="${CMAKE_BINARY_DIR}/hil-artifacts")

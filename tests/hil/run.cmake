# HIL: `coopnav run` itself on vcan + two V4L2 loopback devices (the VM's, by
# tools/hil-run --v4l2), with coopnav-board processes, `coopnav twin` feeding
# the cameras and an IRTrans server; candump judges the bus. Label release-only:
# tools/check runs it in the release build (about 4 minutes in the emulated VM),
# not under the sanitizers.
coopnav_add_hil_test(NAME hil_run
  SOURCES ${CMAKE_CURRENT_LIST_DIR}/test_run_hil.cpp
  LIBS coopnav_protocol coopnav_ir DEPENDS coopnav coopnav-board TIMEOUT 900 V4L2
  LABELS release-only)
target_compile_definitions(hil_run PRIVATE
  COOPNAV_EXE="$<TARGET_FILE:coopnav>"
  COOPNAV_BOARD_EXE="$<TARGET_FILE:coopnav-board>"
  COOPNAV_CONFIG_DIR="${CMAKE_SOURCE_DIR}/config")

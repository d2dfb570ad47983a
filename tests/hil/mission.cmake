# HIL: the main job with --can on vcan. The coopnav executable is
# started as a real process; candump judges the traffic. A whole mission in the
# emulated VM is a long HIL run: release build only (label release-only), like hil_run.
coopnav_add_hil_test(NAME hil_mission_can
  SOURCES ${CMAKE_CURRENT_LIST_DIR}/test_mission_can_hil.cpp
  LIBS coopnav_protocol DEPENDS coopnav TIMEOUT 420
  LABELS release-only)
target_compile_definitions(hil_mission_can PRIVATE
  COOPNAV_EXE="$<TARGET_FILE:coopnav>"
  COOPNAV_SCENARIO_DIR="${CMAKE_SOURCE_DIR}/tools/scenarios"
  COOPNAV_CONFIG_DIR="${CMAKE_SOURCE_DIR}/config")

# coopnav run: the built executable's start-up errors on a
# machine without the hardware — each a one-line message naming the thing,
# exit status 2 — and --help. Links coopnav_ir for an in-process IRTrans server.
coopnav_add_test(NAME test_cmd_run
  SOURCES ${CMAKE_CURRENT_LIST_DIR}/test_cmd_run.cpp
  LIBS coopnav_ir coopnav_warnings
  LABELS unit TIMEOUT 240)  # seven runs of the executable: 12 s alone in the ASan build, over 60 s beside a build
add_dependencies(test_cmd_run coopnav)
target_compile_definitions(test_cmd_run PRIVATE COOPNAV_EXE="$<TARGET_FILE:coopnav>"
                                                COOPNAV_CONFIG_DIR="${CMAKE_SOURCE_DIR}/config")

# HostLoop::request_stop() (what SIGINT/SIGTERM do in `coopnav run`).
coopnav_add_test(NAME test_run_operator_stop
  SOURCES ${CMAKE_CURRENT_LIST_DIR}/test_run_operator_stop.cpp
  LIBS coopnav_loop coopnav_can coopnav_warnings
  LABELS unit TIMEOUT 60)
target_compile_definitions(test_run_operator_stop PRIVATE COOPNAV_CONFIG_DIR="${CMAKE_SOURCE_DIR}/config")

# coopnav sim: the scenario's seed is the run's default seed.
coopnav_add_test(NAME test_cmd_sim
  SOURCES ${CMAKE_CURRENT_LIST_DIR}/test_cmd_sim.cpp
  LIBS coopnav_warnings
  LABELS unit TIMEOUT 120)
add_dependencies(test_cmd_sim coopnav)
target_compile_definitions(test_cmd_sim PRIVATE COOPNAV_EXE="$<TARGET_FILE:coopnav>"
                                                COOPNAV_SCENARIO_DIR="${CMAKE_SOURCE_DIR}/tools/scenarios")

# Ctrl-C during coopnav sim / coopnav slam: the outputs of what ran are written.
coopnav_add_test(NAME test_cmd_operator_stop
  SOURCES ${CMAKE_CURRENT_LIST_DIR}/test_cmd_operator_stop.cpp
  LIBS coopnav_warnings
  LABELS unit TIMEOUT 300)
add_dependencies(test_cmd_operator_stop coopnav)
target_compile_definitions(test_cmd_operator_stop PRIVATE COOPNAV_EXE="$<TARGET_FILE:coopnav>")

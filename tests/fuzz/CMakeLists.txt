# libFuzzer targets (preset fuzz only: COOPNAV_FUZZ, clang). Each target
# fuzz_<name> reads outside bytes the way the project does and checks the
# invariants its comment lists; its corpus is corpus/<name>/ (seeds in git,
# kept small). CTest label `fuzz`: each target runs for COOPNAV_FUZZ_SECONDS
# on a scratch copy of its corpus (the committed corpus is never written).
# tools/fuzz runs one target for longer. docs/reliability.md, "Fuzzing".
set(COOPNAV_FUZZ_SECONDS 10 CACHE STRING "Seconds each fuzz target runs under ctest -L fuzz")
add_custom_target(coopnav_fuzz_targets)

# coopnav_add_fuzz_target(NAME <name> SOURCES <files...> LIBS <targets...> [ARGS <libFuzzer flags...>])
function(coopnav_add_fuzz_target)
  cmake_parse_arguments(F "" "NAME" "SOURCES;LIBS;ARGS" ${ARGN})
  set(target fuzz_${F_NAME})
  # A hang is a finding: any input that takes over 10 s (under ASan) is
  # reported as a timeout with the input saved (libFuzzer's default is 1200 s).
  set(F_ARGS -timeout=10 ${F_ARGS})
  add_executable(${target} ${F_SOURCES})
  target_include_directories(${target} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(${target} PRIVATE coopnav_warnings coopnav_protocol ${F_LIBS})
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
  add_dependencies(coopnav_fuzz_targets ${target})
  set(corpus ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${F_NAME})
  set(scratch ${CMAKE_CURRENT_BINARY_DIR}/ctest-corpus/${F_NAME})
  # The run: a scratch corpus (new inputs go there), the committed seeds read only.
  add_test(NAME ${target}
    COMMAND ${CMAKE_COMMAND} -E env ASAN_OPTIONS=detect_leaks=1:abort_on_error=0 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
      ${CMAKE_CURRENT_SOURCE_DIR}/run_fuzz_test.sh $<TARGET_FILE:${target}> ${scratch} ${corpus} ${COOPNAV_FUZZ_SECONDS}
      ${CMAKE_CURRENT_BINARY_DIR}/crashes/${F_NAME} ${F_ARGS})
  math(EXPR timeout "${COOPNAV_FUZZ_SECONDS} + 120")
  set_tests_properties(${target} PROPERTIES LABELS fuzz TIMEOUT ${timeout})
endfunction()

# Build time (tools/check runs this build): the Eigen-heavy solvers no fuzz
# target reaches (camera calibration, P4P) compile at -O0, still instrumented;
# they are linked only because coopnav_loop links their libraries.
set_source_files_properties(
  ${CMAKE_SOURCE_DIR}/host/calibration/src/zhang_closed_form.cpp ${CMAKE_SOURCE_DIR}/host/calibration/src/refinement.cpp
  ${CMAKE_SOURCE_DIR}/host/calibration/src/crossing_refiner.cpp ${CMAKE_SOURCE_DIR}/host/calibration/src/reprojection.cpp
  ${CMAKE_SOURCE_DIR}/host/calibration/src/homography.cpp ${CMAKE_SOURCE_DIR}/host/calibration/src/line_grid_detector.cpp
  ${CMAKE_SOURCE_DIR}/host/calibration/src/calibrate.cpp ${CMAKE_SOURCE_DIR}/host/calibration/src/pattern_spec.cpp
  DIRECTORY ${CMAKE_SOURCE_DIR}/host/calibration PROPERTIES COMPILE_OPTIONS -O0)
set_source_files_properties(
  ${CMAKE_SOURCE_DIR}/host/pose/src/humanoid_pose.cpp ${CMAKE_SOURCE_DIR}/host/pose/src/kamata_p4p.cpp
  ${CMAKE_SOURCE_DIR}/host/pose/src/pose_refine.cpp
  DIRECTORY ${CMAKE_SOURCE_DIR}/host/pose PROPERTIES COMPILE_OPTIONS -O0)

# CAN receive paths: host gate, host loop, the boards.
coopnav_add_fuzz_target(NAME protocol_rx_filter SOURCES fuzz_protocol_rx_filter.cpp LIBS coopnav_can ARGS -max_len=4096)
coopnav_add_fuzz_target(NAME board_link SOURCES fuzz_board_link.cpp LIBS coopnav_loop ARGS -max_len=4096)
coopnav_add_fuzz_target(NAME firmware_rx SOURCES fuzz_firmware_rx.cpp
  LIBS coopnav_firmware_core coopnav_firmware_fake ARGS -max_len=4096)
# IRTrans line parsers: the client's replies, the simulator's server.
coopnav_add_fuzz_target(NAME irtrans_client SOURCES fuzz_irtrans_client.cpp LIBS coopnav_ir ARGS -max_len=4096)
coopnav_add_fuzz_target(NAME irtrans_server SOURCES fuzz_irtrans_server.cpp LIBS coopnav_ir ARGS -max_len=4096)
# YAML and camera files.
coopnav_add_fuzz_target(NAME yaml_document SOURCES fuzz_yaml_document.cpp LIBS coopnav_common
  ARGS -max_len=8192 -dict=${CMAKE_CURRENT_SOURCE_DIR}/yaml.dict)
coopnav_add_fuzz_target(NAME host_config SOURCES fuzz_host_config.cpp LIBS coopnav_loop
  ARGS -max_len=16384 -dict=${CMAKE_CURRENT_SOURCE_DIR}/yaml.dict)
coopnav_add_fuzz_target(NAME scenario SOURCES fuzz_scenario.cpp LIBS coopnav_sim_scenario
  ARGS -max_len=16384 -dict=${CMAKE_CURRENT_SOURCE_DIR}/yaml.dict)
coopnav_add_fuzz_target(NAME camera_file SOURCES fuzz_camera_file.cpp LIBS coopnav_calibration
  ARGS -max_len=4096 -dict=${CMAKE_CURRENT_SOURCE_DIR}/yaml.dict)
# Image pipelines: bounded time per frame (-timeout=10 above, seconds per input under ASan).
coopnav_add_fuzz_target(NAME floor_lines SOURCES fuzz_floor_lines.cpp LIBS coopnav_vision
  ARGS -max_len=250000)
coopnav_add_fuzz_target(NAME floor_observer SOURCES fuzz_floor_observer.cpp LIBS coopnav_loop
  ARGS -max_len=60000)
target_compile_definitions(fuzz_floor_observer PRIVATE COOPNAV_FUZZ_SIM_CONFIG="${CMAKE_SOURCE_DIR}/config/sim.yaml")
coopnav_add_fuzz_target(NAME rhombus_detector SOURCES fuzz_rhombus_detector.cpp LIBS coopnav_vision
  ARGS -max_len=310000)

# The binary seeds (CAN sequences, rendered frames): make_seeds.cpp; not part
# of coopnav_fuzz_targets, built when asked.
add_executable(make_seeds EXCLUDE_FROM_ALL make_seeds.cpp)
target_link_libraries(make_seeds PRIVATE coopnav_warnings coopnav_sim_world coopnav_protocol)

# Protocol interop tests: our generated codec against candied
# (npm, installed by `tools/npm-install tests/interop` from package-lock.json) and
# can-utils. See docs/protocol.md.
find_program(NODE node)
find_program(LOG2LONG log2long)
if(NOT NODE OR NOT LOG2LONG)
  message(WARNING "node or can-utils' log2long not found (run tools/setup): test_protocol_interop not built")
  return()
endif()

coopnav_add_test(NAME test_protocol_interop
  SOURCES
    ${CMAKE_CURRENT_SOURCE_DIR}/test_protocol_interop.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/candump_log.cpp
  LIBS coopnav_protocol coopnav_test_support
  LABELS interop
  TIMEOUT 120)
target_include_directories(test_protocol_interop PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_SOURCE_DIR}/tests/protocol)
target_compile_definitions(test_protocol_interop PRIVATE
  COOPNAV_NODE="${NODE}"
  COOPNAV_LOG2LONG="${LOG2LONG}"
  COOPNAV_DECODE_SCRIPT="${CMAKE_CURRENT_SOURCE_DIR}/decode_candump.cjs"
  COOPNAV_PROJECT_DBC="${COOPNAV_DBC}"
  COOPNAV_INTEROP_WORK_DIR="${CMAKE_CURRENT_BINARY_DIR}")

# MCAP recordings (host/telemetry McapWriter) judged by @mcap/core (npm, same
# package-lock.json), through tests/interop/read_mcap.cjs.
coopnav_add_test(NAME test_mcap_interop
  SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/test_mcap_interop.cpp
  LIBS coopnav_telemetry coopnav_test_support
  LABELS interop
  TIMEOUT 300)
target_compile_definitions(test_mcap_interop PRIVATE
  COOPNAV_NODE="${NODE}"
  COOPNAV_MCAP_JUDGE="${CMAKE_CURRENT_SOURCE_DIR}/read_mcap.cjs"
  COOPNAV_INTEROP_WORK_DIR="${CMAKE_CURRENT_BINARY_DIR}")

# `coopnav sim --record` judged by @mcap/core and @foxglove/schemas (ajv).
coopnav_add_test(NAME test_record_interop
  SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/test_record_interop.cpp
  LIBS coopnav_test_support
  LABELS interop
  TIMEOUT 600)
add_dependencies(test_record_interop coopnav)
target_compile_definitions(test_record_interop PRIVATE
  COOPNAV_EXE="$<TARGET_FILE:coopnav>"
  COOPNAV_NODE="${NODE}"
  COOPNAV_MCAP_JUDGE="${CMAKE_CURRENT_SOURCE_DIR}/read_mcap.cjs"
  COOPNAV_SCENARIO_DIR="${CMAKE_SOURCE_DIR}/tools/scenarios")

# `coopnav sim --foxglove` judged by @foxglove/ws-protocol's client (over the
# `ws` package) and @foxglove/schemas (ajv), through tests/interop/live_client.cjs;
# the images by OpenCV's decoder.
coopnav_add_test(NAME test_live_interop
  SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/test_live_interop.cpp
  LIBS coopnav_test_support opencv_core opencv_imgcodecs
  LABELS interop
  TIMEOUT 1200)  # about 80 s in a release build; tools/check runs it in the ASan build beside other tests
add_dependencies(test_live_interop coopnav)
target_compile_definitions(test_live_interop PRIVATE
  COOPNAV_EXE="$<TARGET_FILE:coopnav>"
  COOPNAV_NODE="${NODE}"
  COOPNAV_LIVE_JUDGE="${CMAKE_CURRENT_SOURCE_DIR}/live_client.cjs"
  COOPNAV_SCENARIO_DIR="${CMAKE_SOURCE_DIR}/tools/scenarios")
find_program(CHROMIUM chromium)
if(CHROMIUM)
  target_compile_definitions(test_live_interop PRIVATE
    COOPNAV_CHROMIUM="${CHROMIUM}"
    COOPNAV_PAGE_JUDGE="${CMAKE_CURRENT_SOURCE_DIR}/operator_page.cjs"
    COOPNAV_ARTEFACT_DIR="${CMAKE_CURRENT_BINARY_DIR}")
else()
  message(WARNING "chromium not found (run tools/setup): the operator page's test is left out")
endif()

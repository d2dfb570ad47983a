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
  LIBS coopnav_protocol coopnav_test_json
  LABELS interop
  TIMEOUT 120)
target_include_directories(test_protocol_interop PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_SOURCE_DIR}/tests/protocol)
target_compile_definitions(test_protocol_interop PRIVATE
  COOPNAV_NODE="${NODE}"
  COOPNAV_LOG2LONG="${LOG2LONG}"
  COOPNAV_DECODE_SCRIPT="${CMAKE_CURRENT_SOURCE_DIR}/decode_candump.cjs"
  COOPNAV_PROJECT_DBC="${COOPNAV_DBC}"
  COOPNAV_INTEROP_WORK_DIR="${CMAKE_CURRENT_BINARY_DIR}")

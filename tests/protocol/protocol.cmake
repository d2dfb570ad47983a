# Protocol codec tests (owner: protocol). See docs/protocol.md.

# The codec compiled like firmware code (-fno-exceptions -fno-rtti, -Werror).
add_library(coopnav_protocol_freestanding_probe STATIC ${CMAKE_CURRENT_SOURCE_DIR}/freestanding_probe.cpp)
target_link_libraries(coopnav_protocol_freestanding_probe PRIVATE coopnav_protocol coopnav_freestanding)

coopnav_add_test(NAME test_protocol_codec
  SOURCES
    ${CMAKE_CURRENT_SOURCE_DIR}/codec_round_trip_test.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/codec_sequence_test.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/codec_rejection_test.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/codec_family_table_test.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/freestanding_probe_test.cpp
  LIBS coopnav_protocol coopnav_protocol_freestanding_probe
  LABELS unit
  TIMEOUT 120)

coopnav_add_test(NAME test_protocol_dbcgen
  SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/dbcgen_test.cpp
  LABELS unit
  TIMEOUT 120)
target_compile_definitions(test_protocol_dbcgen PRIVATE
  COOPNAV_PYTHON="${COOPNAV_PYTHON}"
  COOPNAV_DBCGEN="${COOPNAV_DBCGEN}"
  COOPNAV_PROJECT_DBC="${COOPNAV_DBC}"
  COOPNAV_BAD_DBC_DIR="${CMAKE_CURRENT_SOURCE_DIR}/bad"
  COOPNAV_PROTOCOL_DOC="${CMAKE_SOURCE_DIR}/docs/protocol.md")

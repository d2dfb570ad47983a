# Protocol codec tests. See docs/protocol.md.

# The codec compiled like firmware code (-fno-exceptions -fno-rtti, -Werror).
add_library(coopnav_protocol_freestanding_probe STATIC ${CMAKE_CURRENT_SOURCE_DIR}/freestanding_probe.cpp)
target_link_libraries(coopnav_protocol_freestanding_probe PRIVATE coopnav_protocol coopnav_freestanding)

coopnav_add_test(NAME test_protocol_codec
  SOURCES
    ${CMAKE_CURRENT_SOURCE_DIR}/test_codec_round_trip.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/test_codec_sequence.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/test_codec_rejection.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/test_codec_family_table.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/test_freestanding_probe.cpp
  LIBS coopnav_protocol coopnav_protocol_freestanding_probe
  LABELS unit
  TIMEOUT 120)

coopnav_add_test(NAME test_protocol_dbcgen
  SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/test_dbcgen.cpp
  LIBS coopnav_test_support
  LABELS unit
  TIMEOUT 120)
target_compile_definitions(test_protocol_dbcgen PRIVATE
  COOPNAV_PYTHON="${COOPNAV_PYTHON}"
  COOPNAV_DBCGEN="${COOPNAV_DBCGEN}"
  COOPNAV_DBCGEN_BATCH="${CMAKE_CURRENT_SOURCE_DIR}/dbcgen_batch.py"
  COOPNAV_PROJECT_DBC="${COOPNAV_DBC}"
  COOPNAV_BAD_DBC_DIR="${CMAKE_CURRENT_SOURCE_DIR}/bad"
  COOPNAV_PROTOCOL_DOC="${CMAKE_SOURCE_DIR}/docs/protocol.md")

# The generated header compiled for the boards' MCU (Cortex-M3) with the firmware's flags.
find_program(COOPNAV_ARM_GXX arm-none-eabi-g++)
if(COOPNAV_ARM_GXX)
  add_test(NAME test_protocol_arm_compile
    COMMAND ${COOPNAV_ARM_GXX} -std=c++20 -Os -mcpu=cortex-m3 -mthumb
      -Wall -Wextra -Wpedantic -Wconversion -Wshadow -Wdouble-promotion -Werror -fno-exceptions -fno-rtti
      -I${COOPNAV_GENERATED_DIR} -I${CMAKE_SOURCE_DIR}/shared/include
      -c ${CMAKE_CURRENT_SOURCE_DIR}/freestanding_probe.cpp -o ${CMAKE_CURRENT_BINARY_DIR}/freestanding_probe_arm.o)
  set_tests_properties(test_protocol_arm_compile PROPERTIES LABELS unit TIMEOUT 120)
else()
  message(STATUS "arm-none-eabi-g++ not found: test_protocol_arm_compile not registered")
endif()

# Property tests of the generator (tests/protocol/dbcgen_properties.py, Hypothesis):
# generated DBC text gives a header that compiles or a FILE:LINE refusal.
# Label `property` only: tools/check runs it once, in the debug build.
# Needs a Python with Debian's python3-hypothesis (tools/setup): the build's
# interpreter, or /usr/bin/python3 when that one lacks the module (a pyenv
# python3 first in PATH, say).
set(COOPNAV_HYPOTHESIS_PYTHON "")
foreach(candidate IN ITEMS ${COOPNAV_PYTHON} /usr/bin/python3)
  execute_process(COMMAND ${candidate} -c "import hypothesis" RESULT_VARIABLE no_hypothesis OUTPUT_QUIET ERROR_QUIET)
  if(no_hypothesis EQUAL 0)
    set(COOPNAV_HYPOTHESIS_PYTHON ${candidate})
    break()
  endif()
endforeach()
if(COOPNAV_HYPOTHESIS_PYTHON)
  add_test(NAME test_dbcgen_properties
    COMMAND ${COOPNAV_HYPOTHESIS_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/dbcgen_properties.py
      ${COOPNAV_DBCGEN} ${CMAKE_CXX_COMPILER} ${CMAKE_SOURCE_DIR}/shared/include --examples 60)
else()
  # Registered anyway, so a machine without the module fails loudly instead of skipping.
  add_test(NAME test_dbcgen_properties
    COMMAND ${CMAKE_COMMAND} -E echo "test_dbcgen_properties: no Python with hypothesis (tools/setup installs python3-hypothesis)")
  set_tests_properties(test_dbcgen_properties PROPERTIES WILL_FAIL ON)
endif()
set_tests_properties(test_dbcgen_properties PROPERTIES LABELS property TIMEOUT 300)

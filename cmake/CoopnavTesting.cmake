# coopnav_add_test(NAME <name> SOURCES <files...> [LIBS <targets...>]
#                  [LABELS <labels...>] [TIMEOUT <s>] [ARGS <args...>])
#
# One CppUTest executable registered with CTest. LABELS default to "unit".
# CppUTest's own new/delete leak tracker is off (ASan/LSan do that job, and
# the tracker's macro-redefinition of `new` breaks the standard headers).
# Debian's CppUTestConfig.cmake points at /usr/lib/include (broken in 4.0-2),
# so CppUTest is found through pkg-config.
find_package(PkgConfig REQUIRED)
pkg_check_modules(CPPUTEST REQUIRED IMPORTED_TARGET cpputest)

add_library(coopnav_test_main STATIC ${CMAKE_SOURCE_DIR}/tests/support/cpputest_main.cpp)
target_link_libraries(coopnav_test_main PUBLIC PkgConfig::CPPUTEST coopnav_warnings)
target_compile_definitions(coopnav_test_main PUBLIC CPPUTEST_MEM_LEAK_DETECTION_DISABLED)
target_include_directories(coopnav_test_main PUBLIC ${CMAKE_SOURCE_DIR}/tests/support)

# Counting allocations of one thread (tests/support/allocation_counter.hpp):
# link into a test that proves a path does not allocate.
add_library(coopnav_allocation_counter OBJECT ${CMAKE_SOURCE_DIR}/tests/support/allocation_counter.cpp)
target_include_directories(coopnav_allocation_counter PUBLIC ${CMAKE_SOURCE_DIR}/tests/support)
target_link_libraries(coopnav_allocation_counter PRIVATE coopnav_warnings)

# What tests use to run third-party judges and read what they print
# (tests/support): run_command.hpp (a shell command's output and status) and the
# tests' one JSON reader, strict_json.hpp (strict RFC 8259: summary.json, the judges' JSON).
add_library(coopnav_test_support OBJECT ${CMAKE_SOURCE_DIR}/tests/support/strict_json.cpp
                                        ${CMAKE_SOURCE_DIR}/tests/support/run_command.cpp)
target_include_directories(coopnav_test_support PUBLIC ${CMAKE_SOURCE_DIR}/tests/support)
target_link_libraries(coopnav_test_support PUBLIC coopnav_telemetry PRIVATE coopnav_warnings)

function(coopnav_add_test)
  cmake_parse_arguments(T "" "NAME;TIMEOUT" "SOURCES;LIBS;LABELS;ARGS" ${ARGN})
  if(NOT T_NAME OR NOT T_SOURCES)
    message(FATAL_ERROR "coopnav_add_test needs NAME and SOURCES")
  endif()
  if(NOT T_LABELS)
    set(T_LABELS unit)
  endif()
  if(NOT T_TIMEOUT)
    set(T_TIMEOUT 300)
  endif()
  add_executable(${T_NAME} ${T_SOURCES})
  target_link_libraries(${T_NAME} PRIVATE coopnav_test_main ${T_LIBS})
  # -v lists each test; -c colour off for logs.
  add_test(NAME ${T_NAME} COMMAND ${T_NAME} -v ${T_ARGS})
  set_tests_properties(${T_NAME} PROPERTIES LABELS "${T_LABELS}" TIMEOUT ${T_TIMEOUT})
endfunction()

# coopnav_add_benchmark(NAME <name> SOURCES <files...> [LIBS <targets...>])
#
# A benchmark executable: prints its figures (and the ratio against the
# reference implementation it runs in the same process). Not a CTest test;
# tools/bench builds the release preset and runs every benchmark listed in
# <build>/benchmarks.txt.
function(coopnav_add_benchmark)
  cmake_parse_arguments(B "" "NAME" "SOURCES;LIBS" ${ARGN})
  add_executable(${B_NAME} ${B_SOURCES})
  target_link_libraries(${B_NAME} PRIVATE coopnav_warnings ${B_LIBS})
  # Figures under ASan mean nothing: the sanitizer build (tools/check's
  # host-debug) builds a benchmark only when asked by name; the release build
  # (tools/check too) compiles them all.
  if(COOPNAV_SANITIZE)
    set_target_properties(${B_NAME} PROPERTIES EXCLUDE_FROM_ALL TRUE)
  endif()
  set_property(GLOBAL APPEND PROPERTY COOPNAV_BENCHMARKS "$<TARGET_FILE:${B_NAME}>")
endfunction()

# Hardware-in-the-loop tests (label hil): cmake/CoopnavHil.cmake defines
# coopnav_add_hil_test(), which runs a test on vcan directly or inside the VM.
include(CoopnavHil OPTIONAL)

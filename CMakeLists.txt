# coopnav: host stack, board firmware (POSIX port) and tests.
# The ARM firmware is a separate configure with the toolchain in
# cmake/toolchain-arm-none-eabi.cmake (preset "firmware-arm").
cmake_minimum_required(VERSION 3.25)
project(coopnav VERSION 0.1.0 LANGUAGES C CXX ASM)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)

# ccache (tools/setup installs it) caches compilations across build trees and
# clean clones: a rebuild of an unchanged file is a cache hit. Off: -DCOOPNAV_CCACHE=OFF.
option(COOPNAV_CCACHE "Compile through ccache when it is installed" ON)
if(COOPNAV_CCACHE)
  find_program(COOPNAV_CCACHE_PROGRAM ccache)
  if(COOPNAV_CCACHE_PROGRAM)
    set(CMAKE_C_COMPILER_LAUNCHER ${COOPNAV_CCACHE_PROGRAM})
    set(CMAKE_CXX_COMPILER_LAUNCHER ${COOPNAV_CCACHE_PROGRAM})
  endif()
endif()
include(CoopnavFlags)
include(CoopnavModules)

option(COOPNAV_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(COOPNAV_BUILD_HOST "Build the host stack and its tests (off for the ARM firmware build)" ON)
option(COOPNAV_EIGEN_NO_MALLOC_CHECK "Enable EIGEN_RUNTIME_NO_MALLOC checks (on in debug builds)" ON)
# One Eigen configuration for every target (an ODR matter: Eigen's inline
# allocation functions differ with and without the macro). Debug builds only;
# the hook costs nothing while allocation is allowed, and tests forbid it around
# real-time calls with Eigen::internal::set_is_malloc_allowed(false).
if(COOPNAV_EIGEN_NO_MALLOC_CHECK)
  add_compile_definitions($<$<CONFIG:Debug>:EIGEN_RUNTIME_NO_MALLOC>)
endif()

# The libFuzzer build (preset "fuzz", clang): every library instrumented for
# coverage and ASan + UBSan; tests/fuzz links each target with the fuzzer's main.
option(COOPNAV_FUZZ "Build the libFuzzer targets of tests/fuzz only (clang; preset fuzz)" OFF)
if(COOPNAV_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "COOPNAV_FUZZ needs clang (-fsanitize=fuzzer): use the preset fuzz")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
elseif(COOPNAV_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

# Generated protocol codec (from protocols/coopnav.dbc), used by every side.
add_subdirectory(protocols)
# MCU-and-host code: no heap, no exceptions, no RTTI.
add_subdirectory(shared)
# Board firmware: portable cores; the POSIX port on host builds, the STM32 port on ARM.
add_subdirectory(firmware)

if(COOPNAV_BUILD_HOST)
  find_package(Eigen3 3.4 REQUIRED NO_MODULE)
  find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs calib3d videoio highgui)
  find_package(yaml-cpp REQUIRED)
  find_package(zstd REQUIRED CONFIG)
  find_package(Threads REQUIRED)
  add_subdirectory(host)
  enable_testing()
  include(CoopnavTesting)
  if(COOPNAV_FUZZ)
    add_subdirectory(tests/fuzz)
  else()
    add_subdirectory(tests)
  endif()
endif()

if(COOPNAV_BUILD_HOST)
  get_property(COOPNAV_BENCHMARK_LIST GLOBAL PROPERTY COOPNAV_BENCHMARKS)
  list(JOIN COOPNAV_BENCHMARK_LIST "\n" COOPNAV_BENCHMARK_LINES)
  file(GENERATE OUTPUT ${CMAKE_BINARY_DIR}/benchmarks.txt CONTENT "${COOPNAV_BENCHMARK_LINES}\n")
endif()

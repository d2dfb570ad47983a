# Hardware-in-the-loop tests on vcan (CTest label "hil").
#
#   coopnav_add_hil_test(NAME <name> SOURCES <files...> [LIBS <targets...>]
#                        [TIMEOUT <s>] [ARGS <args...>] [PROCESSORS <n>]
#                        [DEPENDS <targets...>] [LABELS <labels...>] [V4L2])
#
# Builds a CppUTest executable (main: tests/support/cpputest_main.cpp) linked
# with coopnav_hil_support (tests/hil/support: RAII vcan interface with a
# unique name, child processes with a timeout, candump/cansend capture) and
# registers a CTest test labelled "hil" whose command is
#   tools/hil-run --name <name> --cache <build>/vcan-vm --timeout <TIMEOUT> -- <exe> -v <ARGS>
# tools/hil-run runs it directly when this kernel can create vcan, otherwise
# inside the QEMU VM of tools/vcan-vm (one VM boot per test, ~6 s under
# software emulation; the kernel and initramfs are cached in <build>/vcan-vm).
# The test itself creates the vcan interfaces it needs (coopnav::hil::VcanInterface).
#
#   TIMEOUT     limit of the test's run, VM boot included (default 120 s);
#               CTest's own limit is TIMEOUT + 30 s. A timeout is a failure.
#   PROCESSORS  CTest PROCESSORS property (default 1); use 2 for tests that
#               need two busy processes (throughput), so CTest does not run
#               another test beside them on a 2-core machine.
#   DEPENDS     other executables the test starts (e.g. a board's POSIX build):
#               they are built first. Pass their paths to the test with
#               target_compile_definitions(<name> PRIVATE
#                 MY_BOARD_EXE="$<TARGET_FILE:my_board>").
#   LABELS      more CTest labels besides "hil" (e.g. release-only: tools/check
#               runs it in the release build only, not under the sanitizers)
#   V4L2        the test needs the two V4L2 loopback devices (coopnav-twin-0/1)
#               rather than vcan: tools/hil-run --v4l2 (directly when this
#               kernel has them, else the VM with tools/vcan-vm --v4l2). The
#               test exits 77 when it finds no devices; CTest reports that as
#               skipped (SKIP_RETURN_CODE), not passed.
#
# Example (tests/hil/firmware.cmake):
#   coopnav_add_hil_test(NAME hil_wheel_board SOURCES test_wheel_board.cpp
#                        LIBS coopnav_can DEPENDS coopnav_wheel_board_posix TIMEOUT 90)
#   target_compile_definitions(hil_wheel_board PRIVATE
#     WHEEL_BOARD_EXE="$<TARGET_FILE:coopnav_wheel_board_posix>")
set(COOPNAV_HIL_RUN ${CMAKE_SOURCE_DIR}/tools/hil-run)
set(COOPNAV_VCAN_VM_CACHE ${CMAKE_BINARY_DIR}/vcan-vm)

function(coopnav_add_hil_test)
  cmake_parse_arguments(T "V4L2" "NAME;TIMEOUT;PROCESSORS" "SOURCES;LIBS;ARGS;DEPENDS;LABELS" ${ARGN})
  if(NOT T_NAME OR NOT T_SOURCES)
    message(FATAL_ERROR "coopnav_add_hil_test needs NAME and SOURCES")
  endif()
  if(NOT T_TIMEOUT)
    set(T_TIMEOUT 120)
  endif()
  if(NOT T_PROCESSORS)
    set(T_PROCESSORS 1)
  endif()
  add_executable(${T_NAME} ${T_SOURCES})
  target_link_libraries(${T_NAME} PRIVATE coopnav_test_main coopnav_hil_support ${T_LIBS})
  if(T_DEPENDS)
    add_dependencies(${T_NAME} ${T_DEPENDS})
  endif()
  math(EXPR ctest_timeout "${T_TIMEOUT} + 30")
  set(run_options)
  set(fixtures coopnav_vcan_vm_cache)
  if(T_V4L2)
    set(run_options --v4l2)
    list(APPEND fixtures coopnav_vcan_vm_cache_v4l2)
    coopnav_add_hil_v4l2_prepare()
  endif()
  add_test(NAME ${T_NAME}
           COMMAND ${COOPNAV_HIL_RUN} --name ${T_NAME} --cache ${COOPNAV_VCAN_VM_CACHE} ${run_options}
                   --timeout ${T_TIMEOUT} -- $<TARGET_FILE:${T_NAME}> -v ${T_ARGS})
  set_tests_properties(${T_NAME} PROPERTIES LABELS "hil;${T_LABELS}" TIMEOUT ${ctest_timeout}
                       PROCESSORS ${T_PROCESSORS}
                       # One HIL test at a time: each may boot a VM, and their
                       # timing checks must not share two cores with another VM.
                       RESOURCE_LOCK coopnav_hil
                       FIXTURES_REQUIRED "${fixtures}")
  if(T_V4L2)
    set_tests_properties(${T_NAME} PROPERTIES SKIP_RETURN_CODE 77)
  endif()
endfunction()

# Builds the VM cache's V4L2 part (tools/vcan-vm --v4l2: v4l2loopback built
# against the VM kernel's headers, ~1 min once) before the tests that need it;
# registered by the first coopnav_add_hil_test(... V4L2). It passes when that
# part cannot be built: those tests then skip, saying why.
function(coopnav_add_hil_v4l2_prepare)
  if(NOT TEST coopnav_vcan_vm_prepare_v4l2)
    add_test(NAME coopnav_vcan_vm_prepare_v4l2
             COMMAND ${COOPNAV_HIL_RUN} --prepare --v4l2 --cache ${COOPNAV_VCAN_VM_CACHE})
    set_tests_properties(coopnav_vcan_vm_prepare_v4l2 PROPERTIES LABELS hil TIMEOUT 900
                         FIXTURES_SETUP coopnav_vcan_vm_cache_v4l2 FIXTURES_REQUIRED coopnav_vcan_vm_cache)
  endif()
endfunction()

# Builds the VM cache once before any HIL test (a no-op when the kernel has
# vcan or the cache is ready), so parallel HIL tests do not all wait on it.
if(NOT TEST coopnav_vcan_vm_prepare)
  add_test(NAME coopnav_vcan_vm_prepare
           COMMAND ${COOPNAV_HIL_RUN} --prepare --cache ${COOPNAV_VCAN_VM_CACHE})
  set_tests_properties(coopnav_vcan_vm_prepare PROPERTIES LABELS hil TIMEOUT 600
                       FIXTURES_SETUP coopnav_vcan_vm_cache)
endif()

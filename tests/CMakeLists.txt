# Tests mirror the source tree; each folder registers its own executables with
# coopnav_add_test() (cmake/CoopnavTesting.cmake) and labels them.
# (tests/fuzz is the libFuzzer build's alone: the top-level CMakeLists.txt
# adds it instead of this folder when COOPNAV_FUZZ is on.)
coopnav_add_present_subdirectories(
  support shared protocol firmware
  host
  hil interop bench)

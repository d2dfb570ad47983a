# Tests mirror the source tree; each folder registers its own executables with
# coopnav_add_test() (cmake/CoopnavTesting.cmake) and labels them.
coopnav_add_present_subdirectories(
  support shared protocol firmware
  host
  hil interop bench fuzz)

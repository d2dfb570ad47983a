# Board firmware: HAL interfaces, portable cores and ports.
#   hal/   interfaces the cores are written against (every build)
#   core/  wheel and pan-tilt board cores (every build)
#   fake/  in-memory HAL for tests and the simulator (host only)
#   plant/ motor/encoder/servo models (host only)
#   ports/ posix (host) or stm32f1 (cross build), see ports/CMakeLists.txt
coopnav_add_present_subdirectories(hal core bootloader)
if(NOT CMAKE_CROSSCOMPILING)
  coopnav_add_present_subdirectories(fake plant)
endif()
coopnav_add_present_subdirectories(ports)

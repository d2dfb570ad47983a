# The POSIX port (coopnav-board on SocketCAN / in-process bus) needs the host
# stack's coopnav_can, so it is built only on host builds; the STM32F103 port
# only when cross-compiling with cmake/toolchain-arm-none-eabi.cmake.
if(CMAKE_CROSSCOMPILING)
  coopnav_add_present_subdirectories(stm32f1)
elseif(COOPNAV_BUILD_HOST)
  coopnav_add_present_subdirectories(posix)
endif()

# Compile flags for our own code. Third-party headers (Eigen, OpenCV) are
# included as SYSTEM so their warnings do not fail our build.
add_library(coopnav_warnings INTERFACE)
target_compile_options(coopnav_warnings INTERFACE
  -Wall -Wextra -Wpedantic -Wconversion -Wshadow -Wdouble-promotion -Werror)

# For shared/ and firmware/: code that must run on the MCU.
add_library(coopnav_freestanding INTERFACE)
target_compile_options(coopnav_freestanding INTERFACE
  $<$<COMPILE_LANGUAGE:CXX>:-fno-exceptions -fno-rtti>)
target_link_libraries(coopnav_freestanding INTERFACE coopnav_warnings)

# The coopnav executable: main.cpp dispatches to subcommands, one per
# cmd_<name>.cpp in this folder (each registers itself, see command.hpp).
file(GLOB COOPNAV_COMMAND_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cmd_*.cpp)
add_executable(coopnav main.cpp command.cpp operator_stop.cpp resources.cpp ${COOPNAV_COMMAND_SOURCES})
target_include_directories(coopnav PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
get_property(COOPNAV_HOST_MODULE_LIST GLOBAL PROPERTY COOPNAV_HOST_MODULES)
target_link_libraries(coopnav PRIVATE coopnav_warnings ${COOPNAV_HOST_MODULE_LIST} opencv_core opencv_imgcodecs)
include(CoopnavVersion)
coopnav_version_target(coopnav_version)
target_link_libraries(coopnav PRIVATE coopnav_version)

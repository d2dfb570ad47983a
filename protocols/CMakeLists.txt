# The protocol, defined once: coopnav.dbc -> generated C++ codec in the build
# folder (never committed). tools/dbcgen.py is the generator.
find_package(Python3 REQUIRED COMPONENTS Interpreter)

set(COOPNAV_DBC ${CMAKE_CURRENT_SOURCE_DIR}/coopnav.dbc CACHE INTERNAL "")
set(COOPNAV_GENERATED_DIR ${CMAKE_BINARY_DIR}/generated CACHE INTERNAL "")
set(COOPNAV_PROTOCOL_HEADER ${COOPNAV_GENERATED_DIR}/coopnav/protocol.hpp)
set(COOPNAV_DBCGEN ${CMAKE_SOURCE_DIR}/tools/dbcgen.py CACHE INTERNAL "")
set(COOPNAV_PYTHON ${Python3_EXECUTABLE} CACHE INTERNAL "")
file(GLOB COOPNAV_DBCGEN_FILES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/tools/dbcgen*.py ${CMAKE_SOURCE_DIR}/tools/dbcgen/*.py)

add_custom_command(
  OUTPUT ${COOPNAV_PROTOCOL_HEADER}
  COMMAND ${Python3_EXECUTABLE} ${COOPNAV_DBCGEN} ${COOPNAV_DBC} -o ${COOPNAV_PROTOCOL_HEADER}
  DEPENDS ${COOPNAV_DBC} ${COOPNAV_DBCGEN_FILES}
  COMMENT "Generating coopnav/protocol.hpp from coopnav.dbc"
  VERBATIM)
add_custom_target(coopnav_protocol_codegen DEPENDS ${COOPNAV_PROTOCOL_HEADER})

add_library(coopnav_protocol INTERFACE)
target_include_directories(coopnav_protocol INTERFACE ${COOPNAV_GENERATED_DIR})
# The generated codec encodes into coopnav::CanFrame (shared/can_frame.hpp).
target_link_libraries(coopnav_protocol INTERFACE coopnav_shared)
add_dependencies(coopnav_protocol coopnav_protocol_codegen)

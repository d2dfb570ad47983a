# coopnav_ir: the humanoid's IR link (IRTrans client) and the IRTrans ASCII
# protocol, plus the IR command table generated from protocols/robosapien_ir.tsv.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
set(COOPNAV_IR_TABLE ${CMAKE_SOURCE_DIR}/protocols/robosapien_ir.tsv)
set(COOPNAV_IR_HEADER ${CMAKE_BINARY_DIR}/generated/coopnav/ir/ir_codes.hpp)
add_custom_command(
  OUTPUT ${COOPNAV_IR_HEADER}
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_SOURCE_DIR}/tools/irgen.py ${COOPNAV_IR_TABLE} -o ${COOPNAV_IR_HEADER}
  DEPENDS ${COOPNAV_IR_TABLE} ${CMAKE_SOURCE_DIR}/tools/irgen.py
  COMMENT "Generating coopnav/ir/ir_codes.hpp from robosapien_ir.tsv"
  VERBATIM)
add_custom_target(coopnav_ir_codegen DEPENDS ${COOPNAV_IR_HEADER})

file(GLOB coopnav_ir_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(coopnav_ir STATIC ${coopnav_ir_SOURCES})
target_include_directories(coopnav_ir PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include ${CMAKE_BINARY_DIR}/generated)
target_link_libraries(coopnav_ir PUBLIC coopnav_shared Threads::Threads PRIVATE coopnav_common coopnav_warnings)
add_dependencies(coopnav_ir coopnav_ir_codegen)
coopnav_register_host_module(coopnav_ir)

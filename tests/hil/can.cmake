# HIL tests of the SocketCAN transport (host/can) on vcan, can-utils as judges.
# Run with: ctest -L hil (directly, or inside the VM of tools/vcan-vm).
coopnav_add_hil_test(NAME hil_can_socketcan
  SOURCES ${CMAKE_CURRENT_LIST_DIR}/test_socketcan_hil.cpp
          ${CMAKE_CURRENT_LIST_DIR}/test_protocol_gate_hil.cpp
          ${CMAKE_CURRENT_LIST_DIR}/test_vcan_interface_hil.cpp
  LIBS coopnav_can coopnav_allocation_counter TIMEOUT 240)

# The second process of the throughput test: sends sequence-numbered frames at a fixed rate.
add_executable(hil_can_peer ${CMAKE_CURRENT_LIST_DIR}/hil_can_peer.cpp)
target_link_libraries(hil_can_peer PRIVATE coopnav_can coopnav_warnings)

coopnav_add_hil_test(NAME hil_can_throughput
  SOURCES ${CMAKE_CURRENT_LIST_DIR}/test_throughput_hil.cpp
  LIBS coopnav_can DEPENDS hil_can_peer TIMEOUT 240 PROCESSORS 2)
target_compile_definitions(hil_can_throughput PRIVATE HIL_CAN_PEER_EXE="$<TARGET_FILE:hil_can_peer>")

# The support library's parts that need no vcan (child processes, candump parser): a unit test.
coopnav_add_test(NAME test_hil_support
  SOURCES ${CMAKE_CURRENT_LIST_DIR}/test_hil_support.cpp
  LIBS coopnav_hil_support TIMEOUT 60)

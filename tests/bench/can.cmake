# bench_can_socketcan: frames/s capacity and send-to-receive latency of
# SocketCanPort on vcan, against raw CAN_RAW read()/write() in the same process.
# Needs vcan: when this kernel has none it re-runs itself inside tools/vcan-vm.
coopnav_add_benchmark(NAME bench_can_socketcan
  SOURCES ${CMAKE_CURRENT_LIST_DIR}/bench_can_socketcan.cpp
  LIBS coopnav_can coopnav_hil_support)
target_compile_definitions(bench_can_socketcan PRIVATE
  COOPNAV_VCAN_VM="${CMAKE_SOURCE_DIR}/tools/vcan-vm"
  COOPNAV_VCAN_VM_CACHE="${CMAKE_BINARY_DIR}/vcan-vm")

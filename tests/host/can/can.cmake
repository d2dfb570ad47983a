# coopnav_can unit tests (no kernel CAN needed): the in-process bus, frame
# conversion and error-frame decoding, the protocol receive gate.
coopnav_add_test(NAME test_can_inprocess_bus
  SOURCES ${CMAKE_CURRENT_LIST_DIR}/test_inprocess_bus.cpp
  LIBS coopnav_can TIMEOUT 60)
coopnav_add_test(NAME test_can_socketcan_frame
  SOURCES ${CMAKE_CURRENT_LIST_DIR}/test_socketcan_frame.cpp
          ${CMAKE_CURRENT_LIST_DIR}/test_socketcan_port_offline.cpp
  LIBS coopnav_can TIMEOUT 60)
coopnav_add_test(NAME test_can_protocol_rx_filter
  SOURCES ${CMAKE_CURRENT_LIST_DIR}/test_protocol_rx_filter.cpp
  LIBS coopnav_can TIMEOUT 60)
# Real-time paths do not allocate (every malloc/new of the thread counted).
coopnav_add_test(NAME test_can_no_allocation
  SOURCES ${CMAKE_CURRENT_LIST_DIR}/test_realtime_no_allocation.cpp
  LIBS coopnav_can coopnav_allocation_counter TIMEOUT 60)

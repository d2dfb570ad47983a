# Faults injected into the world simulator: a babbling node at bus capacity.
coopnav_add_test(NAME test_bus_flood
  SOURCES ${CMAKE_CURRENT_LIST_DIR}/test_bus_flood.cpp
  LIBS coopnav_sim coopnav_test_support coopnav_warnings
  LABELS unit TIMEOUT 300)
target_compile_definitions(test_bus_flood PRIVATE COOPNAV_SCENARIO_DIR="${CMAKE_SOURCE_DIR}/tools/scenarios"
                                                  COOPNAV_CONFIG_DIR="${CMAKE_SOURCE_DIR}/config")

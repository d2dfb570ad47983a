# Mission scenario files: the `mission` section (docs/scenarios.md),
# its validation, and the bundled tools/scenarios/straight5m.yaml and curve90.yaml.
coopnav_add_test(NAME test_scenario_mission
  SOURCES ${CMAKE_CURRENT_LIST_DIR}/test_scenario_mission.cpp
  LIBS coopnav_sim coopnav_navigation coopnav_warnings
  LABELS unit TIMEOUT 60)
target_compile_definitions(test_scenario_mission PRIVATE COOPNAV_SCENARIO_DIR="${CMAKE_SOURCE_DIR}/tools/scenarios")

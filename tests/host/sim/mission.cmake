# The main job in simulation: goals over seeds (label goal: tools/check runs
# them in the release build), determinism, the loop thread's allocation proof,
# failure behaviour.
coopnav_add_test(NAME test_mission_goals
  SOURCES ${CMAKE_CURRENT_LIST_DIR}/test_mission_goals.cpp
  LIBS coopnav_sim coopnav_warnings
  LABELS goal TIMEOUT 900 ARGS -n Straight5m)
target_compile_definitions(test_mission_goals PRIVATE COOPNAV_SCENARIO_DIR="${CMAKE_SOURCE_DIR}/tools/scenarios"
                                                      COOPNAV_CONFIG_DIR="${CMAKE_SOURCE_DIR}/config")
set_tests_properties(test_mission_goals PROPERTIES ENVIRONMENT "COOPNAV_SEEDS=1-5")
add_test(NAME test_mission_goals_seeds_6_10 COMMAND test_mission_goals -v -n Straight5m)
set_tests_properties(test_mission_goals_seeds_6_10 PROPERTIES ENVIRONMENT "COOPNAV_SEEDS=6-10" LABELS goal TIMEOUT 900)
add_test(NAME test_mission_goals_curve90 COMMAND test_mission_goals -v -n Curve90)
set_tests_properties(test_mission_goals_curve90 PROPERTIES LABELS goal TIMEOUT 600)
coopnav_add_test(NAME test_mission_runs
  SOURCES ${CMAKE_CURRENT_LIST_DIR}/test_mission_runs.cpp
  LIBS coopnav_sim coopnav_allocation_counter coopnav_warnings
  LABELS unit TIMEOUT 600)
target_compile_definitions(test_mission_runs PRIVATE COOPNAV_SCENARIO_DIR="${CMAKE_SOURCE_DIR}/tools/scenarios"
                                                     COOPNAV_CONFIG_DIR="${CMAKE_SOURCE_DIR}/config")

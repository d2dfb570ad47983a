# The main job in simulation: goals over seeds (label goal: tools/check runs
# them in the release build), determinism, the loop thread's allocation proof,
# failure behaviour. Each mission's ten seeds run as two tests (seeds 1-5 and
# 6-10, COOPNAV_SEEDS) so that CTest runs them in parallel.
coopnav_add_test(NAME test_mission_goals
  SOURCES ${CMAKE_CURRENT_LIST_DIR}/test_mission_goals.cpp
  LIBS coopnav_sim coopnav_warnings
  LABELS goal TIMEOUT 900 ARGS -n Straight5m)
target_compile_definitions(test_mission_goals PRIVATE COOPNAV_SCENARIO_DIR="${CMAKE_SOURCE_DIR}/tools/scenarios"
                                                      COOPNAV_CONFIG_DIR="${CMAKE_SOURCE_DIR}/config")
set_tests_properties(test_mission_goals PROPERTIES ENVIRONMENT "COOPNAV_SEEDS=1-5")
add_test(NAME test_mission_goals_seeds_6_10 COMMAND test_mission_goals -v -n Straight5m)
set_tests_properties(test_mission_goals_seeds_6_10 PROPERTIES ENVIRONMENT "COOPNAV_SEEDS=6-10" LABELS goal TIMEOUT 900)
foreach(mission Curve90MeetsTheGoals Uturn180 Square Scurve Curve90Obstacle)
  string(TOLOWER ${mission} lower)
  string(REPLACE "meetsthegoals" "" lower ${lower})
  foreach(seeds 1-5 6-10)
    string(REPLACE "-" "_" suffix ${seeds})
    add_test(NAME test_mission_goals_${lower}_seeds_${suffix} COMMAND test_mission_goals -v -n ${mission})
    set_tests_properties(test_mission_goals_${lower}_seeds_${suffix} PROPERTIES ENVIRONMENT "COOPNAV_SEEDS=${seeds}"
                         LABELS goal TIMEOUT 900)
  endforeach()
endforeach()
coopnav_add_test(NAME test_mission_runs
  SOURCES ${CMAKE_CURRENT_LIST_DIR}/test_mission_runs.cpp
  LIBS coopnav_sim coopnav_allocation_counter coopnav_warnings
  LABELS unit TIMEOUT 600)
target_compile_definitions(test_mission_runs PRIVATE COOPNAV_SCENARIO_DIR="${CMAKE_SOURCE_DIR}/tools/scenarios"
                                                     COOPNAV_CONFIG_DIR="${CMAKE_SOURCE_DIR}/config")
# The lens variants (k1 = -0.3 on both cameras) and webcam resolutions: goals,
# the map against the pinhole scenario's; 640x480 over ten seeds in two halves.
coopnav_add_test(NAME test_mission_lens
  SOURCES ${CMAKE_CURRENT_LIST_DIR}/test_mission_lens.cpp
  LIBS coopnav_sim coopnav_warnings
  LABELS goal TIMEOUT 1800 ARGS -n EverySeed)
target_compile_definitions(test_mission_lens PRIVATE COOPNAV_SCENARIO_DIR="${CMAKE_SOURCE_DIR}/tools/scenarios"
                                                     COOPNAV_CONFIG_DIR="${CMAKE_SOURCE_DIR}/config")
set_tests_properties(test_mission_lens PROPERTIES ENVIRONMENT "COOPNAV_SEEDS=1-5")
add_test(NAME test_mission_lens_seeds_6_10 COMMAND test_mission_lens -v -n EverySeed)
set_tests_properties(test_mission_lens_seeds_6_10 PROPERTIES ENVIRONMENT "COOPNAV_SEEDS=6-10" LABELS goal TIMEOUT 1800)
add_test(NAME test_mission_lens_resolutions COMMAND test_mission_lens -v -n EachResolution)
set_tests_properties(test_mission_lens_resolutions PROPERTIES LABELS goal TIMEOUT 3600)
add_test(NAME test_mission_lens_map COMMAND test_mission_lens -v -n PinholeMap)
set_tests_properties(test_mission_lens_map PROPERTIES LABELS goal TIMEOUT 1800)
# Frames 60 ms old: curve90's goals and its map against zero-latency frames.
coopnav_add_test(NAME test_mission_latency
  SOURCES ${CMAKE_CURRENT_LIST_DIR}/test_mission_latency.cpp
  LIBS coopnav_sim coopnav_warnings
  LABELS goal TIMEOUT 1800)
target_compile_definitions(test_mission_latency PRIVATE COOPNAV_SCENARIO_DIR="${CMAKE_SOURCE_DIR}/tools/scenarios"
                                                        COOPNAV_CONFIG_DIR="${CMAKE_SOURCE_DIR}/config")

# The main job in simulation: goals over seeds, determinism, the loop thread's
# allocation proof, failure behaviour. Labels of the goal tests (release build):
#   goal       tools/check runs them: straight5m's ten seeds, seed 1 of curve90,
#              uturn180, square and scurve (a few minutes on two cores);
#   goal-full  the other nine seeds of those, the lens and latency variants:
#              `ctest --preset host-release -L goal-full` (about 40 minutes);
#   goal-open  goals not met today (curve90-obstacle: the robot's footprint
#              enters the box; docs/mission.md), run by hand, never by tools/check.
# COOPNAV_SEEDS picks the seeds a test runs.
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
  set(first_label goal)
  set(rest_label goal-full)
  if(mission STREQUAL "Curve90Obstacle")
    set(first_label goal-open)
    set(rest_label goal-open)
  endif()
  add_test(NAME test_mission_goals_${lower}_seed_1 COMMAND test_mission_goals -v -n ${mission})
  set_tests_properties(test_mission_goals_${lower}_seed_1 PROPERTIES ENVIRONMENT "COOPNAV_SEEDS=1"
                       LABELS ${first_label} TIMEOUT 900)
  foreach(seeds 2-5 6-10)
    string(REPLACE "-" "_" suffix ${seeds})
    add_test(NAME test_mission_goals_${lower}_seeds_${suffix} COMMAND test_mission_goals -v -n ${mission})
    set_tests_properties(test_mission_goals_${lower}_seeds_${suffix} PROPERTIES ENVIRONMENT "COOPNAV_SEEDS=${seeds}"
                         LABELS ${rest_label} TIMEOUT 1800)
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
  LABELS goal-full TIMEOUT 1800 ARGS -n EverySeed)
target_compile_definitions(test_mission_lens PRIVATE COOPNAV_SCENARIO_DIR="${CMAKE_SOURCE_DIR}/tools/scenarios"
                                                     COOPNAV_CONFIG_DIR="${CMAKE_SOURCE_DIR}/config")
set_tests_properties(test_mission_lens PROPERTIES ENVIRONMENT "COOPNAV_SEEDS=1-5")
add_test(NAME test_mission_lens_seeds_6_10 COMMAND test_mission_lens -v -n EverySeed)
set_tests_properties(test_mission_lens_seeds_6_10 PROPERTIES ENVIRONMENT "COOPNAV_SEEDS=6-10" LABELS goal-full TIMEOUT 1800)
add_test(NAME test_mission_lens_resolutions COMMAND test_mission_lens -v -n EachResolution)
set_tests_properties(test_mission_lens_resolutions PROPERTIES LABELS goal-full TIMEOUT 3600)
add_test(NAME test_mission_lens_map COMMAND test_mission_lens -v -n PinholeMap)
set_tests_properties(test_mission_lens_map PROPERTIES LABELS goal-full TIMEOUT 1800)
# Frames 60 ms old: curve90's goals and its map against zero-latency frames.
coopnav_add_test(NAME test_mission_latency
  SOURCES ${CMAKE_CURRENT_LIST_DIR}/test_mission_latency.cpp
  LIBS coopnav_sim coopnav_warnings
  LABELS goal-full TIMEOUT 1800)
target_compile_definitions(test_mission_latency PRIVATE COOPNAV_SCENARIO_DIR="${CMAKE_SOURCE_DIR}/tools/scenarios"
                                                        COOPNAV_CONFIG_DIR="${CMAKE_SOURCE_DIR}/config")
# Uneven light (straight5m-gradient, straight5m-shadow; the local threshold):
# the goals and the map against the evenly lit floor and the global threshold.
coopnav_add_test(NAME test_mission_lighting
  SOURCES ${CMAKE_CURRENT_LIST_DIR}/test_mission_lighting.cpp
  LIBS coopnav_sim coopnav_warnings
  LABELS goal TIMEOUT 900)
target_compile_definitions(test_mission_lighting PRIVATE COOPNAV_SCENARIO_DIR="${CMAKE_SOURCE_DIR}/tools/scenarios"
                                                         COOPNAV_CONFIG_DIR="${CMAKE_SOURCE_DIR}/config")

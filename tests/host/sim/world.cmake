# World simulator: boards on the in-process bus, kinematics,
# IRTrans, rendering geometry, determinism, scenario sections.
coopnav_add_test(NAME test_world
  SOURCES ${CMAKE_CURRENT_LIST_DIR}/test_world_boards.cpp
          ${CMAKE_CURRENT_LIST_DIR}/test_world_irtrans.cpp
          ${CMAKE_CURRENT_LIST_DIR}/test_world_spec.cpp
          ${CMAKE_CURRENT_LIST_DIR}/test_world_robot.cpp
  LIBS coopnav_sim_world coopnav_allocation_counter
  LABELS unit TIMEOUT 120)
coopnav_add_test(NAME test_world_render
  SOURCES ${CMAKE_CURRENT_LIST_DIR}/test_world_render.cpp
  LIBS coopnav_sim_world
  LABELS unit TIMEOUT 120)

# Scene renderer and floor renderer.
coopnav_add_test(NAME test_scene_renderer
  SOURCES ${CMAKE_CURRENT_LIST_DIR}/test_scene_renderer.cpp
          ${CMAKE_CURRENT_LIST_DIR}/test_floor_renderer.cpp
  LIBS coopnav_sim_render coopnav_warnings
  LABELS unit TIMEOUT 120)

# Marker, humanoid and distractor planes on the scene renderer.
coopnav_add_test(NAME test_marker_renderer
  SOURCES ${CMAKE_CURRENT_LIST_DIR}/test_marker_renderer.cpp
  LIBS coopnav_sim_render coopnav_warnings
  LABELS unit TIMEOUT 60)

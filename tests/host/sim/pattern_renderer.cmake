# Calibration patterns on the scene renderer.
coopnav_add_test(NAME test_pattern_renderer
  SOURCES test_pattern_renderer.cpp
  LIBS coopnav_sim_render
  LABELS unit TIMEOUT 120)

# Fast camera frames for the world simulator: the ray cache
# and CameraFrameRenderer against the reference ray caster sim::render.
coopnav_add_test(NAME test_camera_frame_renderer
  SOURCES ${CMAKE_CURRENT_LIST_DIR}/test_camera_frame_renderer.cpp
  LIBS coopnav_sim_world coopnav_warnings
  LABELS unit TIMEOUT 120)
target_compile_definitions(test_camera_frame_renderer PRIVATE COOPNAV_SCENARIO_DIR="${CMAKE_SOURCE_DIR}/tools/scenarios")

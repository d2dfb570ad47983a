# Scene renderer and floor renderer (owner: vision).
# The renderer's two sources are built into a small library of their own, so
# its tests (and the floor-vision tests that render images) link only what
# they test, not the whole simulator.
if(NOT TARGET coopnav_floor_renderer_for_tests)
  add_library(coopnav_floor_renderer_for_tests STATIC
    ${CMAKE_SOURCE_DIR}/host/sim/src/scene_renderer.cpp
    ${CMAKE_SOURCE_DIR}/host/sim/src/floor_renderer.cpp)
  target_include_directories(coopnav_floor_renderer_for_tests PUBLIC ${CMAKE_SOURCE_DIR}/host/sim/include)
  target_link_libraries(coopnav_floor_renderer_for_tests PUBLIC coopnav_common opencv_core opencv_imgproc
                        PRIVATE coopnav_warnings)
endif()
coopnav_add_test(NAME test_scene_renderer
  SOURCES ${CMAKE_CURRENT_LIST_DIR}/test_scene_renderer.cpp
          ${CMAKE_CURRENT_LIST_DIR}/test_floor_renderer.cpp
  LIBS coopnav_floor_renderer_for_tests coopnav_warnings
  LABELS unit TIMEOUT 120)

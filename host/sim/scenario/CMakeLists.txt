# coopnav_sim_scenario: the scenario files (the SLAM sections, the world's
# sections), the two cameras they define and the scripted robot path.
file(GLOB coopnav_sim_scenario_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(coopnav_sim_scenario STATIC ${coopnav_sim_scenario_SOURCES})
target_include_directories(coopnav_sim_scenario PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(coopnav_sim_scenario PUBLIC coopnav_sim_render coopnav_common coopnav_estimation
                                           coopnav_navigation coopnav_pose coopnav_vision opencv_core opencv_imgproc yaml-cpp
                                           PRIVATE coopnav_warnings)
coopnav_register_host_module(coopnav_sim_scenario)

coopnav_add_test(NAME test_humanoid_model SOURCES ${CMAKE_CURRENT_LIST_DIR}/test_humanoid_model.cpp LIBS coopnav_sim_world)

coopnav_add_test(NAME test_navigation
                 SOURCES test_polar_controller.cpp test_humanoid_navigator.cpp test_follower.cpp test_mission_path.cpp test_mission_sequencer.cpp
                 LIBS coopnav_navigation)

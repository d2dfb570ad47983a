coopnav_add_test(NAME test_navigation
                 SOURCES test_polar_controller.cpp test_humanoid_navigator.cpp test_follower.cpp test_mission_path.cpp test_mission_sequencer.cpp
                         test_reposition_planner.cpp
                 LIBS coopnav_navigation)
# The humanoid's floor-pose filter (host/navigation humanoid_filter.hpp).
coopnav_add_test(NAME test_humanoid_filter
                 SOURCES test_humanoid_filter.cpp
                 LIBS coopnav_navigation coopnav_allocation_counter
                 LABELS unit)

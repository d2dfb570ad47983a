# Kamata's P4P, the Gauss–Newton refinement, the two-branch planar pose and the humanoid's pose.
coopnav_add_test(NAME test_kamata_p4p
  SOURCES ${CMAKE_CURRENT_LIST_DIR}/test_kamata_p4p.cpp
          ${CMAKE_CURRENT_LIST_DIR}/test_pose_refine.cpp
  LIBS coopnav_pose coopnav_allocation_counter coopnav_warnings
  LABELS unit TIMEOUT 120)
coopnav_add_test(NAME test_humanoid_pose
  SOURCES ${CMAKE_CURRENT_LIST_DIR}/test_humanoid_pose.cpp
  LIBS coopnav_pose coopnav_allocation_counter coopnav_warnings
  LABELS unit TIMEOUT 120)
coopnav_add_test(NAME test_humanoid_end_to_end
  SOURCES ${CMAKE_CURRENT_LIST_DIR}/test_humanoid_end_to_end.cpp
  LIBS coopnav_pose coopnav_vision coopnav_sim_render coopnav_warnings
  LABELS unit TIMEOUT 300)
coopnav_add_test(NAME test_planar_pose
  SOURCES ${CMAKE_CURRENT_LIST_DIR}/test_planar_pose.cpp
  LIBS coopnav_pose coopnav_allocation_counter coopnav_warnings
  LABELS unit TIMEOUT 120)

# host/live: the mission's channel messages and the MCAP recorder.
coopnav_add_test(NAME test_live
  SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/test_mission_feed.cpp
  LIBS coopnav_live coopnav_test_support coopnav_warnings
  LABELS unit TIMEOUT 60)

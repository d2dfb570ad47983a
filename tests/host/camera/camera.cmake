# host/camera: frame conversion in place, the capture thread on a
# scripted source (publishing, wrong-size frames counted, failed reads,
# stop), the YUYV encoder, and the V4L2 source's and sink's start-up errors. No camera needed.
coopnav_add_test(NAME test_camera
  SOURCES ${CMAKE_CURRENT_LIST_DIR}/test_frame_convert.cpp
          ${CMAKE_CURRENT_LIST_DIR}/test_capture_thread.cpp
          ${CMAKE_CURRENT_LIST_DIR}/test_v4l2_source.cpp
          ${CMAKE_CURRENT_LIST_DIR}/test_v4l2_sink.cpp
  LIBS coopnav_camera coopnav_warnings
  LABELS unit TIMEOUT 60)

# HIL: V4l2Sink -> v4l2loopback -> V4l2Source / CaptureThread (host/camera), the
# path of the digital twin's frames into `coopnav run` (docs/twin.md). V4L2
# makes tools/hil-run use the VM's V4L2 part (tools/vcan-vm --v4l2) unless this
# kernel has the two loopback devices itself; without them the test exits 77,
# which CTest reports as skipped, with the reason in its output.
coopnav_add_hil_test(NAME hil_v4l2_loopback V4L2
  SOURCES ${CMAKE_CURRENT_LIST_DIR}/test_v4l2_loopback_hil.cpp
  LIBS coopnav_camera TIMEOUT 600 PROCESSORS 2)

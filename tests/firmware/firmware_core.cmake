# Board firmware unit tests (CppUTest, fake HAL and plant models).
set(_fw_libs coopnav_firmware_core coopnav_firmware_fake)
coopnav_add_test(NAME test_fw_encoder SOURCES ${CMAKE_CURRENT_LIST_DIR}/test_encoder_tracker.cpp
  LIBS ${_fw_libs} TIMEOUT 60)
coopnav_add_test(NAME test_fw_wheel_board SOURCES ${CMAKE_CURRENT_LIST_DIR}/test_wheel_board.cpp
  LIBS ${_fw_libs} TIMEOUT 60)
coopnav_add_test(NAME test_fw_wheel_bad_frames SOURCES ${CMAKE_CURRENT_LIST_DIR}/test_wheel_bad_frames.cpp
  LIBS ${_fw_libs} TIMEOUT 60)
coopnav_add_test(NAME test_fw_wheel_control SOURCES ${CMAKE_CURRENT_LIST_DIR}/test_wheel_control.cpp
  LIBS ${_fw_libs} coopnav_firmware_plant TIMEOUT 60)
coopnav_add_test(NAME test_fw_servo_mapping SOURCES ${CMAKE_CURRENT_LIST_DIR}/test_servo_mapping.cpp
  LIBS ${_fw_libs} TIMEOUT 60)
coopnav_add_test(NAME test_fw_pan_tilt_board SOURCES ${CMAKE_CURRENT_LIST_DIR}/test_pan_tilt_board.cpp
  LIBS ${_fw_libs} TIMEOUT 60)
coopnav_add_test(NAME test_fw_config_record SOURCES ${CMAKE_CURRENT_LIST_DIR}/test_config_record.cpp
  LIBS ${_fw_libs} TIMEOUT 60)
coopnav_add_test(NAME test_fw_plant_models SOURCES ${CMAKE_CURRENT_LIST_DIR}/test_plant_models.cpp
  LIBS coopnav_firmware_plant TIMEOUT 60)

coopnav_add_test(NAME test_common SOURCES test_angles.cpp test_camera_model.cpp test_file_replace.cpp LIBS coopnav_common)

coopnav_add_test(NAME test_ir SOURCES test_irtrans_protocol.cpp test_repeat_scheduler.cpp test_ir_codes.cpp test_ir_link_loopback.cpp test_ir_link_startup.cpp
                 LIBS coopnav_ir)

csb_add_gtest(test_child_process SOURCES test_child_process.cc LIBS csb_process PREFIX process.)

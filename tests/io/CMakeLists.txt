pointshell_gtest(test_io SOURCES test_read_points.cpp test_vtp.cpp LIBS ps_io)

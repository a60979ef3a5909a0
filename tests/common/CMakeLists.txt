pointshell_gtest(test_common SOURCES test_stage.cpp test_atomic_file.cpp LIBS ps_common)

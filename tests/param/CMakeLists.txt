pointshell_gtest(test_param_core
  SOURCES test_operators.cpp test_laplacian.cpp test_harmonic.cpp test_parameterize.cpp test_param_file.cpp
  LIBS ps_param)

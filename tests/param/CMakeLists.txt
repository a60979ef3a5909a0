pointshell_gtest(test_param_core
  SOURCES test_operators.cpp test_laplacian.cpp test_harmonic.cpp
  LIBS ps_param)

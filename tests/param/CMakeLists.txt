pointshell_gtest(test_param_core
  SOURCES test_operators.cpp test_laplacian.cpp test_harmonic.cpp test_parameterize.cpp test_param_file.cpp
  LIBS ps_param)
# param-topology: MLS projection, tracing, Morse function and genus, homology loops and cuts, zeros.
pointshell_gtest(test_param_topology
  SOURCES test_topology.cpp
  LIBS ps_param)

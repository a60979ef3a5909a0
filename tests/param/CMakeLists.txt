pointshell_gtest(test_param_core
  SOURCES test_operators.cpp test_laplacian.cpp test_harmonic.cpp test_parameterize.cpp test_param_file.cpp
  LIBS ps_param)
# param-topology: MLS projection, tracing, Morse function and genus, homology loops and cuts, zeros.
pointshell_gtest(test_param_topology DATA
  SOURCES test_topology.cpp
  LIBS ps_param)
# param-speed: benchmark program, not a test (issue 3 acceptance 5): pointshell vs CGAL LSCM / discrete
# conformal map on the same disk model; run by hand, see docs/BENCHMARKS.md.
add_executable(param_vs_cgal ${PROJECT_SOURCE_DIR}/bench/param_vs_cgal.cpp)
target_link_libraries(param_vs_cgal PRIVATE ps_param CGAL::CGAL pointshell_warnings)
target_compile_definitions(param_vs_cgal PRIVATE CGAL_EIGEN3_ENABLED POINTSHELL_TEST_DATA="${POINTSHELL_TEST_DATA}")
# The genus-2 patches through the shell discretization (only when the shell stage is built).
if(TARGET ps_shell)
  pointshell_gtest(test_param_patches_shell
    SOURCES test_patches_shell.cpp
    LIBS ps_param ps_shell)
  # param-genus0: the genus-0 (bunny) and genus-2 patch decompositions through the shell discretization.
  pointshell_gtest(test_param_genus0_shell DATA
    SOURCES test_genus0_shell.cpp
    LIBS ps_param ps_shell ps_test_bunny)
endif()
# param-genus0: the patch decomposition on genus 0 with b >= 3 and closed genus 2 (sides, seams, layout).
pointshell_gtest(test_param_patches DATA
  SOURCES test_patches.cpp
  LIBS ps_param ps_test_bunny)

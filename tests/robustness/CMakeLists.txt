# The robustness suite: scan-like clouds the pipeline was not tuned on (bench/robustness_families.lua), each
# family a test over several seeds at a small size; every seed must give the true boundary loops and genus
# and a map. The full-size success rates are the benchmark bench/robustness.lua (docs/BENCHMARKS.md).
set(meshes ${POINTSHELL_TEST_DATA}/data/meshes)
function(robustness_family family first last)
  add_test(NAME robustness.${family}
           COMMAND pointshell --quiet ${CMAKE_CURRENT_SOURCE_DIR}/check_family.lua ${meshes} ${family} ${first} ${last})
  set_tests_properties(robustness.${family} PROPERTIES ENVIRONMENT "DISPLAY=" FIXTURES_REQUIRED cgal_data)
endfunction()
# 10 seeds per family; the families not listed (bench/robustness_families.lua) do not pass yet: their rates
# are in docs/BENCHMARKS.md "Robustness".
robustness_family(torus_blue_noise 1 10)
robustness_family(double_torus_blue_noise 1 10)

pointshell_gtest(test_robustness_sampling SOURCES test_sampling.cpp LIBS ps_pointcloud)

# The helpers of the benchmark programs under bench/ (the ladders themselves are benchmarks, not tests):
# the CalculiX deck writer, runner and .dat parser of bench/shell_ladder.lua on a tiny deck (needs ccx,
# Debian package calculix-ccx from scripts/setup-debian.sh; about a second).
set(work ${CMAKE_CURRENT_BINARY_DIR}/ccx_helpers)
file(MAKE_DIRECTORY ${work})
add_test(NAME bench.ccx_helpers COMMAND pointshell ${PROJECT_SOURCE_DIR}/bench/ccx/test_ccx.lua WORKING_DIRECTORY ${work})
set_tests_properties(bench.ccx_helpers PROPERTIES ENVIRONMENT "DISPLAY=")

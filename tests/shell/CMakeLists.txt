# Shell stage tests. One gtest program per file; shell-disc and shell-mech each add theirs.
add_library(ps_shell_test_shapes STATIC analytic_param.cpp)
target_link_libraries(ps_shell_test_shapes PUBLIC ps_shell ps_pointcloud PRIVATE pointshell_warnings)

foreach(t
    # discretization (shell-disc)
    test_mls_basis
    # mechanics (shell-mech)
    )
  pointshell_gtest(${t} SOURCES ${t}.cpp LIBS ps_shell ps_shell_test_shapes)
endforeach()

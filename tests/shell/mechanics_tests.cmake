# Mechanics tests (shell-mech): one gtest program per file.
foreach(t test_kirchhoff_love test_shell_plate test_shell_dynamics test_shell_roof test_shell_nonlinear test_shell_solvers
        test_shell_checkpoint)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${t}.cpp)
    pointshell_gtest(${t} SOURCES ${t}.cpp LIBS ps_shell ps_shell_test_shapes)
  endif()
endforeach()
# Frame-time benchmark (issue 5 acceptance 7): a program, not a test (it prints timings).
add_executable(shell_frame_timing ${PROJECT_SOURCE_DIR}/bench/shell_frame_timing.cpp)
target_link_libraries(shell_frame_timing PRIVATE ps_shell ps_shell_test_shapes pointshell_warnings)
target_include_directories(shell_frame_timing PRIVATE ${PROJECT_SOURCE_DIR})

# Crash safety of the outputs (the pointshell executable killed mid-run) and determinism across runs and
# thread counts. The numerical stress scenarios are scripts/95x (tests script.95x).
foreach(t test_kill_resume test_determinism)
  pointshell_gtest(${t} SOURCES ${t}.cpp LIBS ps_shell ps_io)
  target_compile_definitions(${t} PRIVATE POINTSHELL_EXE="$<TARGET_FILE:pointshell>")
  add_dependencies(${t} pointshell)
endforeach()

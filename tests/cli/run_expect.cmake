# Runs a command and checks its exit status and output:
#   cmake -DEXE=... -DARGS="a;b" -DEXIT=1 -DSTDERR_MATCH=regex -DSTDOUT_MATCH=regex -DWORKDIR=... -P run_expect.cmake
# Also checks that stderr never reports a crash.
string(REPLACE "|" ";" ARGS "${ARGS}")
if(WORKDIR)
  file(MAKE_DIRECTORY ${WORKDIR})
else()
  set(WORKDIR ${CMAKE_CURRENT_BINARY_DIR})
endif()
execute_process(COMMAND ${EXE} ${ARGS} WORKING_DIRECTORY ${WORKDIR}
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 600)
if(NOT "${rc}" STREQUAL "${EXIT}")
  message(FATAL_ERROR "exit status ${rc}, expected ${EXIT}\nstdout:\n${out}\nstderr:\n${err}")
endif()
if(STDERR_MATCH AND NOT err MATCHES "${STDERR_MATCH}")
  message(FATAL_ERROR "stderr does not match '${STDERR_MATCH}':\n${err}")
endif()
if(STDOUT_MATCH AND NOT out MATCHES "${STDOUT_MATCH}")
  message(FATAL_ERROR "stdout does not match '${STDOUT_MATCH}':\n${out}")
endif()
if(err MATCHES "Segmentation|Aborted|terminate called|core dumped")
  message(FATAL_ERROR "the process crashed:\n${err}")
endif()
message(STATUS "ok: exit ${rc}")

# real_models_truth on meshes whose topology is known from their sources: the closed bunny (genus 0), the
# femur (genus 2), knot1 (a knotted tube, genus 1), holes.off (a sheet with 7 holes) and mech-holes-shark
# (genus 0, 4 rims); and two triangles that share only a vertex (not a manifold). Run as cmake -DTOOL=<real_models_truth> -DMESHES=<dir> -P check_truth.cmake.
set(cases
  "bunny00.off|vertices=37706 .* manifold=1 components=1 loops=0 chi=2 genus=0"
  "femur.off|manifold=1 components=1 loops=0 chi=-2 genus=2"
  "knot1.off|manifold=1 components=1 loops=0 chi=0 genus=1"
  "holes.off|manifold=1 components=1 loops=7 chi=-5 genus=0"
  "mech-holes-shark.off|manifold=1 components=1 loops=4 chi=-2 genus=0")
foreach(c ${cases})
  string(REPLACE "|" ";" parts "${c}")
  list(GET parts 0 file)
  list(GET parts 1 expected)
  execute_process(COMMAND ${TOOL} ${MESHES}/${file} OUTPUT_VARIABLE out RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0 OR NOT out MATCHES "${expected}")
    message(FATAL_ERROR "${file}: expected '${expected}', got '${out}' (exit ${rc})")
  endif()
  message(STATUS "${file}: ${out}")
endforeach()

file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/bowtie.off "OFF\n5 2 0\n0 0 0\n1 0 0\n0 1 0\n-1 0 0\n0 -1 0\n3 0 1 2\n3 0 3 4\n")
execute_process(COMMAND ${TOOL} ${CMAKE_CURRENT_BINARY_DIR}/bowtie.off OUTPUT_VARIABLE out RESULT_VARIABLE rc)
if(NOT rc EQUAL 0 OR NOT out MATCHES "manifold=0 components=2 .*reason=a vertex where 2 sheets meet")
  message(FATAL_ERROR "bowtie.off: expected a non-manifold vertex, got '${out}' (exit ${rc})")
endif()

# One static library per pipeline stage, linked in the order data flows: a stage may use the stages
# before it and never the ones after it (param never includes shell). `pointshell_core` bundles them.
add_subdirectory(common)
add_subdirectory(io)
add_subdirectory(pointcloud)
foreach(stage ${POINTSHELL_STAGES})
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${stage}/CMakeLists.txt)
    add_subdirectory(${stage})
  endif()
endforeach()

add_library(pointshell_core INTERFACE)
target_link_libraries(pointshell_core INTERFACE ps_common ps_io ps_pointcloud)
foreach(stage ${POINTSHELL_STAGES})
  if(TARGET ps_${stage})
    target_link_libraries(pointshell_core INTERFACE ps_${stage})
  endif()
endforeach()

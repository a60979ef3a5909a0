# The Lua 5.4 binding: thin wrappers over core, one wrap_<stage>.cpp per stage. No numerics here.
add_library(ps_scripting STATIC
  lua_runtime.cpp
  module.cpp
  wrap_pointcloud.cpp)
target_link_libraries(ps_scripting PUBLIC pointshell_core pointshell_lua PRIVATE pointshell_warnings)
# Stages add their wrappers when they exist (each stage lists its own wrap file).
foreach(stage param shell fracture render)
  if(TARGET ps_${stage} AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/wrap_${stage}.cpp)
    target_sources(ps_scripting PRIVATE wrap_${stage}.cpp)
    target_compile_definitions(ps_scripting PRIVATE POINTSHELL_HAS_${stage})
  endif()
endforeach()

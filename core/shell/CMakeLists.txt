# ps_shell: the meshless Kirchhoff–Love shell (paper §4).
# Discretization is listed here; the mechanics adds its sources from
# mechanics.cmake (target_sources), so the two lists never collide.
add_library(ps_shell STATIC
  seam_map.cpp
  quadtree.cpp
  mls_basis.cpp
  quadrature.cpp
  reference_surface.cpp
  discretization.cpp)
target_link_libraries(ps_shell PUBLIC ps_common ps_pointcloud PRIVATE pointshell_warnings)
if(TARGET ps_param)
  target_link_libraries(ps_shell PUBLIC ps_param)
endif()
include(${CMAKE_CURRENT_SOURCE_DIR}/mechanics.cmake OPTIONAL)

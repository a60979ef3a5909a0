# Global conformal parameterization (paper §3). Sources: one per line.
add_library(ps_param STATIC
  operators.cpp
  laplacian.cpp
  umbrella_laplacian.cpp
  robust_laplacian.cpp
  harmonic.cpp
  integrate.cpp
  chart.cpp
  rectangle_map.cpp
  torus_map.cpp
  parameterize.cpp
  param_file.cpp
  boundary_forms.cpp
  path_cut.cpp
  cut.cpp
  morse.cpp
  critical_points.cpp
  homology.cpp
  trace.cpp
  periods.cpp
  zeros.cpp
  patches.cpp
  domain_lines.cpp
)
target_link_libraries(ps_param PUBLIC ps_pointcloud ps_io pointshell_suitesparse PRIVATE pointshell_warnings)

add_library(ps_common STATIC
  log.cpp
  stage.cpp
  atomic_file.cpp
  progress.cpp
  huge_pages.cpp
  threads.cpp)
target_include_directories(ps_common PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(ps_common PUBLIC Eigen3::Eigen PRIVATE pointshell_warnings)

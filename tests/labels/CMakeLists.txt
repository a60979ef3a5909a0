# The ctest label `slow`: the tests listed in slow.cmake, which the sanitizer build of CI leaves out
# (ctest -LE slow). A gtest case exists only once its program is built, so the list is applied by ctest
# itself (a test include file), after every other folder has added its tests.
set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${CMAKE_CURRENT_SOURCE_DIR}/slow.cmake)

# `unit_tests`: every gtest program of the core stages' folders (what the sanitizer build compiles; the
# executable's own tests, cli. and script., are left to the normal build).
add_custom_target(unit_tests)
foreach(dir common io pointcloud param shell fracture render stress)
  if(IS_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/../${dir})
    get_property(targets DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/../${dir} PROPERTY BUILDSYSTEM_TARGETS)
    foreach(t ${targets})
      if(t MATCHES "^test_")
        add_dependencies(unit_tests ${t})
      endif()
    endforeach()
  endif()
endforeach()

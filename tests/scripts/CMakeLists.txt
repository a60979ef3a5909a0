# Every scenario under scripts/ is also a test: it must run to the end (exit 0). Scripts assert their own
# figures (e.g. a computed value against its reference) and print them.
file(GLOB scenario_scripts CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/scripts/[0-9]*.lua)
foreach(script ${scenario_scripts})
  get_filename_component(name ${script} NAME_WE)
  set(work ${CMAKE_CURRENT_BINARY_DIR}/${name})
  file(MAKE_DIRECTORY ${work})
  add_test(NAME script.${name} COMMAND pointshell ${script} WORKING_DIRECTORY ${work})
  set_tests_properties(script.${name} PROPERTIES ENVIRONMENT
    "DISPLAY=;POINTSHELL_TEST_DATA=${POINTSHELL_TEST_DATA};POINTSHELL_SOURCE_DIR=${PROJECT_SOURCE_DIR}"
    FIXTURES_REQUIRED cgal_data)
endforeach()

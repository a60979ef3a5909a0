# Rendering (issue 4). Each program runs without a display (ctest sets DISPLAY empty; the tests unset it).
pointshell_gtest(test_render_surface SOURCES test_render_surface.cpp LIBS ps_scripting ps_render)
pointshell_gtest(test_render_context SOURCES test_render_context.cpp LIBS ps_scripting ps_render)
pointshell_gtest(test_render_domain SOURCES test_render_domain.cpp LIBS ps_render ps_pointcloud)
pointshell_gtest(test_render_plot SOURCES test_render_plot.cpp LIBS ps_render)
pointshell_gtest(test_pvd SOURCES test_pvd.cpp LIBS ps_io VTK::IOXML VTK::CommonDataModel)
foreach(t test_render_surface test_render_context test_render_domain test_render_plot test_pvd)
  target_include_directories(${t} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
endforeach()

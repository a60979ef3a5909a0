# The executable's behaviour as a user sees it: exit codes and messages (issue 2, acceptance 2 and 7).
set(RUN ${CMAKE_CURRENT_SOURCE_DIR}/run_expect.cmake)
set(WORK ${CMAKE_CURRENT_BINARY_DIR}/work)

# pointshell_cli_test(NAME EXIT code [STDERR regex] [STDOUT regex] ARGS ...)
function(pointshell_cli_test name)
  cmake_parse_arguments(T "" "EXIT;STDERR;STDOUT" "ARGS" ${ARGN})
  string(REPLACE ";" "|" args "${T_ARGS}")
  add_test(NAME cli.${name} COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:pointshell> "-DARGS=${args}"
    -DEXIT=${T_EXIT} "-DSTDERR_MATCH=${T_STDERR}" "-DSTDOUT_MATCH=${T_STDOUT}" -DWORKDIR=${WORK}/${name} -P ${RUN})
  set_tests_properties(cli.${name} PROPERTIES ENVIRONMENT
    "DISPLAY=;POINTSHELL_TEST_DATA=${POINTSHELL_TEST_DATA}" FIXTURES_REQUIRED cgal_data)
endfunction()

set(S ${CMAKE_CURRENT_SOURCE_DIR})
pointshell_cli_test(help EXIT 0 STDOUT "usage: pointshell" ARGS --help)
pointshell_cli_test(version EXIT 0 STDOUT "pointshell [0-9]+\\.[0-9]+" ARGS --version)
pointshell_cli_test(unknown_flag EXIT 2 STDERR "unknown option '--frobnicate'" ARGS --frobnicate)
pointshell_cli_test(missing_script EXIT 2 STDERR "cannot read script nowhere.lua" ARGS nowhere.lua)
pointshell_cli_test(default_scenario EXIT 0 STDOUT "wrote pointshell-out" ARGS)
pointshell_cli_test(script_error EXIT 1 STDERR "script_error.lua:4: boom.*traceback" ARGS ${S}/script_error.lua)
pointshell_cli_test(syntax_error EXIT 1 STDERR "syntax_error.lua:3:" ARGS ${S}/syntax_error.lua)
pointshell_cli_test(args EXIT 0 STDOUT "args: a b 2" ARGS ${S}/args.lua a b)

# Bad input: each script writes the bad file itself, asks for it, and must fail with the message.
pointshell_cli_test(bad_missing_file EXIT 1 STDERR "ps.load: .*nope.ply: no such file" ARGS ${S}/bad_input.lua missing_file)
pointshell_cli_test(bad_empty_file EXIT 1 STDERR "ps.load: .*empty.ply: the file is empty" ARGS ${S}/bad_input.lua empty_file)
pointshell_cli_test(bad_unknown_format EXIT 1 STDERR "ps.load: .*points.stl: unknown point format 'stl', expected one of" ARGS ${S}/bad_input.lua unknown_format)
pointshell_cli_test(bad_truncated_ply EXIT 1 STDERR "ps.load: .*truncated.ply: not a valid PLY file, or truncated" ARGS ${S}/bad_input.lua truncated_ply)
pointshell_cli_test(bad_nan EXIT 1 STDERR "ps.load: .*nan.xyz: point 2 has a non-finite coordinate" ARGS ${S}/bad_input.lua nan_coordinates)
pointshell_cli_test(bad_cloud_nan EXIT 1 STDERR "ps.cloud: points\\[2\\] must have 3 finite numbers" ARGS ${S}/bad_input.lua cloud_nan)
pointshell_cli_test(bad_cloud_entry EXIT 1 STDERR "ps.cloud: points\\[2\\] must have 3 numbers" ARGS ${S}/bad_input.lua cloud_bad_entry)
pointshell_cli_test(bad_cloud_empty EXIT 1 STDERR "ps.cloud: points is empty" ARGS ${S}/bad_input.lua cloud_empty)
pointshell_cli_test(bad_inf EXIT 1 STDERR "ps.load: .*inf.off: point 3 has a non-finite coordinate" ARGS ${S}/bad_input.lua inf_coordinates)
pointshell_cli_test(bad_xyz EXIT 1 STDERR "ps.load: .*garbage.xyz: not a valid XYZ file" ARGS ${S}/bad_input.lua bad_xyz)
pointshell_cli_test(bad_directory EXIT 1 STDERR "ps.load: .*is a directory" ARGS ${S}/bad_input.lua directory)
pointshell_cli_test(bad_vtp EXIT 1 STDERR "ps.load: .*broken.vtp: cannot be read" ARGS ${S}/bad_input.lua broken_vtp)
pointshell_cli_test(bad_obj EXIT 1 STDERR "ps.load: .*empty_obj.obj: the file holds no points" ARGS ${S}/bad_input.lua empty_obj)
pointshell_cli_test(duplicates_merged EXIT 0 STDERR "dups.xyz: merged 2 duplicate points" STDOUT "count 3" ARGS ${S}/bad_input.lua duplicates)
pointshell_cli_test(bad_argument_type EXIT 1 STDERR "bad_input.lua:[0-9]+: ps.load: path must be a string \\(got number\\)" ARGS ${S}/bad_input.lua wrong_argument_type)
pointshell_cli_test(bad_unknown_option EXIT 1 STDERR "ps.shapes.torus: unknown option 'radius' \\(valid options: R, r, n, seed\\)" ARGS ${S}/bad_input.lua unknown_option)
pointshell_cli_test(bad_choice EXIT 1 STDERR "ps.Cloud:estimate_normals: invalid method 'svd', expected one of: pca, jet" ARGS ${S}/bad_input.lua bad_choice)
pointshell_cli_test(bad_index EXIT 1 STDERR "ps.Cloud:position: point index 0 is out of range 1..100" ARGS ${S}/bad_input.lua index_out_of_range)
pointshell_cli_test(bad_too_few_points EXIT 1 STDERR "too small to estimate normals with k = 16" ARGS ${S}/bad_input.lua too_few_points)
pointshell_cli_test(bad_vector EXIT 1 STDERR "ps.Cloud:select_sphere: center must have 3 numbers" ARGS ${S}/bad_input.lua bad_vector)
pointshell_cli_test(bad_radius EXIT 1 STDERR "ps.Cloud:cut_hole: cut_hole radius must be positive" ARGS ${S}/bad_input.lua bad_radius)
pointshell_cli_test(bad_callback EXIT 1 STDERR "bad_input.lua:[0-9]+: inside the predicate" ARGS ${S}/bad_input.lua callback_error)
pointshell_cli_test(save_keeps_old_file EXIT 1 STDERR "cannot save points as 'stl'" STDOUT "old file intact" ARGS ${S}/bad_input.lua save_intact)

# Every bound Lua function has its entry in docs/API.md.
pointshell_cli_test(api_documented EXIT 0 STDOUT "bound functions are documented" ARGS ${S}/api_documented.lua)
set_property(TEST cli.api_documented APPEND PROPERTY ENVIRONMENT "POINTSHELL_SOURCE_DIR=${PROJECT_SOURCE_DIR}")

if(TARGET ps_render)
  pointshell_cli_test(bad_render_range EXIT 1 STDERR "option range must have 2 numbers \\{min, max\\}" ARGS ${S}/bad_input.lua render_range)
endif()

# A 100-frame run writes a .pvd series that loads back (needs the shell stage).
if(TARGET ps_shell)
  pointshell_cli_test(run_series EXIT 0 STDOUT "series: 101 frames" ARGS ${S}/run_series.lua)
  # Checkpoints: a resumed run equals the straight one; bad files and a forgotten schedule are clear errors.
  pointshell_cli_test(checkpoint_resume EXIT 0 STDOUT "resumed exactly \\(ps.restore\\(path\\)\\)" ARGS ${S}/checkpoint.lua)
  pointshell_cli_test(checkpoint_resume_with_param EXIT 0 STDOUT "resumed exactly \\(ps.restore\\(path, p\\)\\)" ARGS ${S}/checkpoint.lua with_param)
  pointshell_cli_test(checkpoint_pending EXIT 1 STDERR "Shell:run: run: this shell was restored from a checkpoint whose 1 load\\(s\\) given as functions of time cannot be stored; give them again before running: s:force\\(" ARGS ${S}/checkpoint.lua pending)
  pointshell_cli_test(checkpoint_other_cloud EXIT 1 STDERR "ps.restore: restore: ckpt/other.ckpt was written for another cloud" ARGS ${S}/checkpoint.lua other_cloud)
  pointshell_cli_test(checkpoint_truncated EXIT 1 STDERR "ps.restore: restore: ckpt/cut.ckpt is truncated" ARGS ${S}/checkpoint.lua truncated)
  pointshell_cli_test(checkpoint_not_checkpoint EXIT 1 STDERR "ps.restore: restore: ckpt/text.ckpt is not a pointshell checkpoint" ARGS ${S}/checkpoint.lua not_checkpoint)
  pointshell_cli_test(refine_bad_entry EXIT 1 STDERR "ps.shell: refine\\[2\\] needs exactly one of point = i or points = selection" ARGS ${S}/checkpoint.lua bad_refine)
endif()

# nile check FILE... (DESIGN §8): exit codes and message format.
file(GLOB check_examples RELATIVE ${PROJECT_SOURCE_DIR} CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/examples/specs/*.nile)
list(LENGTH check_examples check_example_count)

nile_cli_test(check.good EXIT 0
  STDOUT "^examples/specs/fig1\\.nile: ok\n$" LINES 1
  ARGS check examples/specs/fig1.nile)
nile_cli_test(check.all_examples EXIT 0
  STDOUT "examples/specs/tutorial\\.nile: ok\n" LINES ${check_example_count}
  ARGS check ${check_examples})
nile_cli_test(check.syntax_error EXIT 1
  STDERR "^tests/specs/invalid/syntax_error\\.nile:3:20: error: expected a subspace name after 'as'\n  dim 0 = start as ;\n                   \\^\n$"
 
  ARGS check tests/specs/invalid/syntax_error.nile)
# A syntax error says what was expected after what: a missing ';' is reported at the next token,
# naming the binding it should have ended.
nile_cli_test(check.missing_semicolon_says_what_was_expected EXIT 1
  STDERR "^tests/specs/invalid/syntax_error_missing_semicolon\\.nile:4:1: error: expected ';' after the binding of 'lens'\n}\n\\^\n$"
  ARGS check tests/specs/invalid/syntax_error_missing_semicolon.nile)
nile_cli_test(check.semantic_error EXIT 1
  STDERR "^tests/specs/invalid/unknown_element\\.nile:3:24: error: unknown element 'strat': did you mean 'start'\\? \\(elements: raw, start1, start, jg, cmj, bn, whitenet, triangle, disc, o2, sobol2\\)\n"
  ARGS check tests/specs/invalid/unknown_element.nile)
# Unknown names list the valid ones and suggest the nearest when it is close; bad values say what
# is allowed (the registry's ranges).
nile_cli_test(check.unknown_setting_lists_the_settings EXIT 1
  STDERR "^tests/specs/invalid/unknown_setting\\.nile:3:3: error: unknown setting 'sample_count' \\(settings: sequence, pixels, spp, seed\\)\n"
  ARGS check tests/specs/invalid/unknown_setting.nile)
nile_cli_test(check.unknown_parameter_suggests_the_nearest EXIT 1
  STDERR "^tests/specs/invalid/unknown_parameter\\.nile:3:14: error: unknown parameter 'resolutoin': did you mean 'resolution'\\? \\(parameters of bn: resolution\\)\n"
  ARGS check tests/specs/invalid/unknown_parameter.nile)
nile_cli_test(check.unknown_role_names_it EXIT 1
  STDERR "^tests/specs/invalid/unknown_role\\.nile:3:17: error: unknown provider role \\(order, sequence or jitter\\) 'shuffle'\n"
  ARGS check tests/specs/invalid/unknown_role.nile)
nile_cli_test(check.bad_parameter_value_gives_the_range EXIT 1
  STDERR "^tests/specs/invalid/bad_value_parameter\\.nile:3:27: error: bad value: resolution of bn is a power of four in \\[4, 65536\\]\n"
  ARGS check tests/specs/invalid/bad_value_parameter.nile)
# Static interval order needs the elements' code: the X3 front end runs the catalogue's check.
nile_cli_test(check.static_order_violation EXIT 1
  STDERR "^tests/specs/invalid/static_order_violation\\.nile:4:11: error: element violates static interval order\n  dim 1 = sobol2 as lens;\n          \\^\n$"
  ARGS check tests/specs/invalid/static_order_violation.nile)
nile_cli_test(check.tab_and_crlf EXIT 1
  STDERR "^tests/specs/invalid/syntax_error_crlf_tab\\.nile:3:19: error: expected a subspace name after 'as'\n\tdim 0 = start as\t;\n\t                \t\\^\n$"
  ARGS check tests/specs/invalid/syntax_error_crlf_tab.nile)
# A UTF-8 byte order mark before the first line is skipped (it used to be a syntax error at 1:1).
nile_cli_test(check.byte_order_mark EXIT 0
  STDOUT "^tests/cli/specs/byte_order_mark\\.nile: ok\n$"
  ARGS check tests/cli/specs/byte_order_mark.nile)
# Every file is checked: the good one is reported ok, the bad one fails the run.
nile_cli_test(check.good_and_bad EXIT 1
  STDOUT "^examples/specs/o2_pairs\\.nile: ok\n$"
  STDERR "tests/specs/invalid/bad_value\\.nile:3:7: error: bad value: spp is a power of two in \\[1, 1048576\\]\n"
  ARGS check tests/specs/invalid/bad_value.nile examples/specs/o2_pairs.nile)
nile_cli_test(check.missing_file EXIT 1
  STDERR "^tests/specs/no_such_file\\.nile: error: cannot read the file\n$"
  ARGS check tests/specs/no_such_file.nile)
nile_cli_test(check.no_files EXIT 2 STDERR "files is required" STDOUT "^$" ARGS check)
nile_cli_test(check.unknown_option EXIT 2 STDERR "--bogus"
  ARGS check --bogus examples/specs/fig1.nile)

# --lint (DESIGN §3, §8): a warning per two subspaces on a pair of dimensions with t >= m/2 at
# m = max(log2 spp, 8), at the later binding; the exit status stays the check's.
nile_cli_test(check.lint_cross_band EXIT 0
  STDOUT "^tests/cli/specs/lint_cross_band\\.nile: ok\n$"
  STDERR "^tests/cli/specs/lint_cross_band\\.nile:5:3: warning: subspaces 'bsdf' \\(SZ dimension 1\\) and 'light' \\(SZ dimension 17\\) form a 2D net with t = 7 at m = 8\n  dim 17 = start as light;\n  \\^\n$"
  ARGS check --lint tests/cli/specs/lint_cross_band.nile)
nile_cli_test(check.lint_array_across_bands EXIT 0
  STDERR "^tests/cli/specs/lint_array_across_bands\\.nile:4:3: warning: subspaces 'path\\[0\\]' \\(SZ dimension 4\\) and 'path\\[16\\]' \\(SZ dimension 20\\) form a 2D net with t = 7 at m = 8\n  dims 4\\.\\.20 = start1 as path;\n  \\^\n$"
  ARGS check --lint tests/cli/specs/lint_array_across_bands.nile)
nile_cli_test(check.lint_one_band_is_silent EXIT 0
  STDOUT "^tests/cli/specs/lint_one_band\\.nile: ok\n$" STDERR "^$"
  ARGS check --lint tests/cli/specs/lint_one_band.nile)
nile_cli_test(check.without_lint_is_silent EXIT 0
  STDOUT "^tests/cli/specs/lint_cross_band\\.nile: ok\n$" STDERR "^$"
  ARGS check tests/cli/specs/lint_cross_band.nile)
# The lint never turns a valid spec into an error (fig1 alone draws 26 warnings), and it leaves
# a bad spec's error and status as they were.
nile_cli_test(check.lint_keeps_every_example_valid EXIT 0
  STDOUT "examples/specs/tutorial\\.nile: ok\n" STDERR "examples/specs/fig1\\.nile:18:3: warning: " LINES ${check_example_count}
  ARGS check --lint ${check_examples})
# The recommended path-tracer spec (docs/CHOOSING.md) keeps its coupled subspaces off poor pairs:
# not one warning.
nile_cli_test(check.lint_path_tracer_is_silent EXIT 0
  STDOUT "^examples/specs/path_tracer\\.nile: ok\n$" STDERR "^$"
  ARGS check --lint examples/specs/path_tracer.nile)
nile_cli_test(check.lint_keeps_errors EXIT 1
  STDOUT "^examples/specs/o2_pairs\\.nile: ok\n$"
  STDERR "tests/specs/invalid/bad_value\\.nile:3:7: error: bad value: spp is a power of two in \\[1, 1048576\\]\n"
  ARGS check --lint tests/specs/invalid/bad_value.nile examples/specs/o2_pairs.nile)
# With sequence sobol the lint reads the Sobol' matrices.
nile_cli_test(check.lint_sobol EXIT 0
  STDERR "^tests/cli/specs/lint_sobol\\.nile:6:3: warning: subspaces 'a' \\(Sobol' dimension 2\\) and 'b' \\(Sobol' dimension 8\\) form a 2D net with t = 4 at m = 8\n  dim 8 = start as b;\n  \\^\n$"
  ARGS check --lint tests/cli/specs/lint_sobol.nile)

# A long line is cut around the caret (60 columns either side, "..." where cut), so an error at the
# end of a huge line prints a few hundred bytes, not the line twice; bytes that are no printable
# text are shown as \xNN. The specs are written here, at configure time.
set(diagnostics_dir ${CMAKE_CURRENT_BINARY_DIR}/diagnostics)
file(MAKE_DIRECTORY ${diagnostics_dir})
string(REPEAT " " 500000 spaces) # the line just under the 1 MiB a spec file holds
file(WRITE ${diagnostics_dir}/long_line.nile "sampler long_line {${spaces}?${spaces}}\n")
string(REPEAT " " 59 window) # CMake's regular expressions have no {n}
nile_cli_test(check.long_line_is_cut_around_the_caret EXIT 1
  STDERR "^[^\n]*/long_line\\.nile:1:500020: error: expected a setting, a binding \\(dim, dims, pairs\\) or '}'\n\\.\\.\\. ${window}\\?${window}\\.\\.\\.\n    ${window}\\^\n$"
  ARGS check ${diagnostics_dir}/long_line.nile)
string(ASCII 1 127 255 binary)
file(WRITE ${diagnostics_dir}/binary_bytes.nile "sampler binary_bytes {\n  spp ${binary};\n}\n")
nile_cli_test(check.non_printable_bytes_are_escaped EXIT 1
  STDERR "^[^\n]*/binary_bytes\\.nile:2:7: error: expected a value \\(a number or a name\\) after the setting's name\n  spp \\\\x01\\\\x7f\\\\xff;\n      \\^\n$"
  ARGS check ${diagnostics_dir}/binary_bytes.nile)

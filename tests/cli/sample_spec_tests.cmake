# nile sample FILE: columns per subspace in binding order, arrays element by element.
set(spec tests/cli/specs/start_only.nile)
set(num "[0-9.e-]+")
string(REPEAT ",${num}" 12 twelve_values)
nile_cli_test(sample_spec_header EXIT 0 LINES 9
  STDOUT "^px,py,s,film.x,film.y,light.x,light.y,d1.x,d1.y,bounce\\[0\\].x,bounce\\[0\\].y,bounce\\[1\\].x,bounce\\[1\\].y,bounce\\[2\\].x,bounce\\[2\\].y\n0,0,0${twelve_values}\n"
  ARGS sample ${spec} --width 2 --height 1)
nile_cli_test(sample_spec_spp_and_passes EXIT 0 LINES 49
  STDOUT "\n0,0,47,[^\n]*\n$"
  ARGS sample ${spec} --width 1 --height 1 --spp 16 --passes 3)
nile_cli_test(sample_spec_region EXIT 0 LINES 5
  STDOUT "\n65535,0,3,[^\n]*\n$"
  ARGS sample ${spec} --width 65536 --height 65536 --region 65535,0,65536,1)
nile_cli_test(sample_spec_seed_changes_values EXIT 0 STDOUT "^px" ARGS sample ${spec} --width 1 --height 1 --seed 99)
nile_cli_test(sample_spec_bad_spp EXIT 2 STDERR "power of two" ARGS sample ${spec} --width 1 --height 1 --spp 12)
nile_cli_test(sample_spec_and_baseline EXIT 2 STDERR "excludes" ARGS sample ${spec} --baseline zsz --width 1 --height 1)
nile_cli_test(sample_spec_dims EXIT 2 STDERR "requires" ARGS sample ${spec} --dims 3 --width 1 --height 1)
nile_cli_test(sample_nothing_to_sample EXIT 2 STDERR "FILE or --baseline" ARGS sample --width 1 --height 1)
nile_cli_test(sample_missing_file EXIT 1 STDERR "no/such.nile" ARGS sample no/such.nile --width 1 --height 1)
nile_cli_test(sample_bad_spec EXIT 1 STDERR "^tests/specs/invalid/unknown_element.nile:[0-9]+:[0-9]+: error: "
  ARGS sample tests/specs/invalid/unknown_element.nile --width 1 --height 1)
# --padded KEY...: two more columns per key, padded dimensions past the spec (the values are
# checked against both samplers by cli.SpecAgreement).
nile_cli_test(sample_spec_padded_columns EXIT 0 LINES 3
  STDOUT "^px,py,s,film.x,film.y,light.x,light.y,d1.x,d1.y,bounce\\[0\\].x,bounce\\[0\\].y,bounce\\[1\\].x,bounce\\[1\\].y,bounce\\[2\\].x,bounce\\[2\\].y,padded\\(7\\).x,padded\\(7\\).y,padded\\(0\\).x,padded\\(0\\).y\n0,0,0${twelve_values},${num},${num},${num},${num}\n"
  ARGS sample ${spec} --width 2 --height 1 --spp 1 --padded 7 0)

# Bad command lines not covered by the other *_tests.cmake files (docs/BAD_INPUT.md lists them
# all): each exits 2 with a message naming the option, and prints no CSV.
# nile sample --baseline
nile_cli_test(bad.sample_spp_zero EXIT 2 STDOUT "^$" STDERR "--spp 0 must be a power of two.*Usage"
  ARGS sample --baseline zsz --dims 2 --width 4 --height 4 --spp 0)
nile_cli_test(bad.sample_spp_negative EXIT 2 STDOUT "^$" STDERR "'-4' is not an integer"
  ARGS sample --baseline zsz --dims 2 --width 4 --height 4 --spp -4)
nile_cli_test(bad.sample_seed_not_a_number EXIT 2 STDOUT "^$" STDERR "--seed"
  ARGS sample --baseline zsz --dims 2 --width 4 --height 4 --seed abc --spp 4)
nile_cli_test(bad.sample_passes_zero EXIT 2 STDOUT "^$" STDERR "--passes"
  ARGS sample --baseline zsz --dims 2 --width 4 --height 4 --passes 0 --spp 4)
nile_cli_test(bad.sample_passes_negative EXIT 2 STDOUT "^$" STDERR "--passes"
  ARGS sample --baseline zsz --dims 2 --width 4 --height 4 --passes -1 --spp 4)
nile_cli_test(bad.sample_dims_negative EXIT 2 STDOUT "^$" STDERR "--dims"
  ARGS sample --baseline zsz --width 4 --height 4 --dims -1 --spp 4)
nile_cli_test(bad.sample_dims_not_a_number EXIT 2 STDOUT "^$" STDERR "--dims"
  ARGS sample --baseline zsz --width 4 --height 4 --dims x --spp 4)
nile_cli_test(bad.sample_dims_overflow EXIT 2 STDOUT "^$" STDERR "--dims"
  ARGS sample --baseline zsz --width 4 --height 4 --dims 99999999999 --spp 4)
nile_cli_test(bad.sample_sobol_dims_beyond_the_table EXIT 2 STDOUT "^$" STDERR "sobol has 3665 dimensions"
  ARGS sample --baseline sobol --width 4 --height 4 --dims 3666 --spp 4)
nile_cli_test(bad.sample_width_not_an_integer EXIT 2 STDOUT "^$" STDERR "--width"
  ARGS sample --baseline zsz --dims 2 --width 4.5 --height 4 --spp 4)
nile_cli_test(bad.sample_missing_width EXIT 2 STDOUT "^$" STDERR "--width"
  ARGS sample --baseline zsz --dims 2 --height 4 --spp 4)
nile_cli_test(bad.sample_option_twice EXIT 2 STDOUT "^$" STDERR "--width"
  ARGS sample --baseline zsz --dims 2 --width 4 --width 5 --height 4 --spp 4)
nile_cli_test(bad.sample_region_three_numbers EXIT 2 STDOUT "^$" STDERR "--region"
  ARGS sample --baseline zsz --dims 2 --width 4 --height 4 --region 0,0,1 --spp 4)
nile_cli_test(bad.sample_region_five_numbers EXIT 2 STDOUT "^$" STDERR "--region"
  ARGS sample --baseline zsz --dims 2 --width 4 --height 4 --region 0,0,1,1,1 --spp 4)
nile_cli_test(bad.sample_region_not_a_number EXIT 2 STDOUT "^$" STDERR "--region"
  ARGS sample --baseline zsz --dims 2 --width 4 --height 4 --region a,0,1,1 --spp 4)
nile_cli_test(bad.sample_region_negative EXIT 2 STDOUT "^$" STDERR "--region"
  ARGS sample --baseline zsz --dims 2 --width 4 --height 4 --region -1,0,1,1 --spp 4)
nile_cli_test(bad.sample_region_empty EXIT 2 STDOUT "^$" STDERR "--region"
  ARGS sample --baseline zsz --dims 2 --width 4 --height 4 --region 1,1,1,2 --spp 4)
nile_cli_test(bad.sample_file_and_baseline EXIT 2 STDOUT "^$" STDERR "FILE excludes --baseline"
  ARGS sample --baseline zsz --dims 2 --width 4 --height 4 extra_argument --spp 4)
nile_cli_test(bad.sample_nothing_given EXIT 2 STDOUT "^$" STDERR "Usage" ARGS sample)
# The global Sobol' index runs out first (64 - 2·16 bits of sample number): an error before any row.
nile_cli_test(bad.sample_sobol_index_exhausted EXIT 2 STDERR "beyond the 64-bit Sobol' index"
  ARGS sample --baseline sobol --dims 0 --width 65536 --height 65536 --spp 1048576 --passes 4097 --region 0,0,1,1)
# An out-of-range --seed (negative, or >= 2^64) is a bad value, not another seed.
nile_cli_test(bad.sample_seed_negative EXIT 2 STDERR "--seed"
  ARGS sample --baseline zsz --dims 2 --width 1 --height 1 --spp 1 --seed -1)
nile_cli_test(bad.sample_seed_too_large EXIT 2 STDERR "--seed"
  ARGS sample --baseline zsz --dims 2 --width 1 --height 1 --spp 1 --seed 18446744073709551616)
nile_cli_test(bad.sample_passes_not_a_number EXIT 2 STDERR "--passes"
  ARGS sample --baseline zsz --dims 2 --width 1 --height 1 --passes 2x --spp 4)
# A baseline has no spec to take its dimensions or spp from: both are required (DESIGN §8).
nile_cli_test(bad.sample_baseline_needs_dims EXIT 2 STDOUT "^$" STDERR "--baseline zsz needs --dims D and --spp N.*Usage"
  ARGS sample --baseline zsz --width 1 --height 1 --spp 4)
nile_cli_test(bad.sample_baseline_needs_spp EXIT 2 STDOUT "^$" STDERR "--baseline zsz needs --dims D and --spp N"
  ARGS sample --baseline zsz --dims 2 --width 1 --height 1)
# --region is four decimal integers: a field that is empty, signed, hexadecimal, a fifth field or
# one past 2^32 - 1 is an error, never skipped or read another way; a leading zero is decimal.
foreach(bad "0x1,0,3,2" "0,0,,3" "0,0,1,1," "+0,0,1,1" "0,0,4294967296,1")
  string(MAKE_C_IDENTIFIER "${bad}" id)
  nile_cli_test(bad.sample_region_field_${id} EXIT 2 STDOUT "^$" STDERR "--region '.*' must be four decimal integers"
    ARGS sample --baseline zsz --dims 2 --width 3 --height 2 --spp 1 --region ${bad})
endforeach()
nile_cli_test(sample_region_leading_zero_is_decimal EXIT 0 LINES 11 STDOUT "\n9,0,0,[^\n]*\n$"
  ARGS sample --baseline zsz --dims 2 --width 10 --height 1 --spp 1 --region 0,0,010,1)
nile_cli_test(bad.sample_dims_hex EXIT 2 STDOUT "^$" STDERR "--dims: '0x3' is not an integer"
  ARGS sample --baseline zsz --dims 0x3 --width 2 --height 1 --spp 1)
nile_cli_test(sample_dims_leading_zero_is_decimal EXIT 0 STDOUT "^px,py,s,film.x,film.y,d0,d1,d2,d3,d4,d5,d6,d7,d8,d9\n"
  ARGS sample --baseline zsz --dims 010 --width 2 --height 1 --spp 1)
# Library messages keep one "nile: error: " prefix, and a pass count past the index names --passes.
nile_cli_test(bad.sample_passes_past_the_index_name_the_option EXIT 2 STDOUT "^$"
  STDERR "^nile: error: --passes 4097: sample [0-9]+ needs more passes than a 64-bit index holds"
  ARGS sample --baseline zsz --dims 2 --width 65536 --height 65536 --spp 1048576 --passes 4097 --region 0,0,1,1)
# nile sample FILE: the command line is checked before the file is read, an --spp that breaks the
# spec's bit budget is reported at the spec's FILE:LINE:COL, and a directory is not a spec file.
nile_cli_test(bad.sample_spec_bad_region_before_missing_file EXIT 2 STDOUT "^$" STDERR "--region X0,Y0,X1,Y1 needs"
  ARGS sample no/such.nile --width 3 --height 2 --region 5,5,9,9)
nile_cli_test(bad.sample_spec_bad_spp_before_missing_file EXIT 2 STDOUT "^$" STDERR "--spp 3 must be a power of two"
  ARGS sample no/such.nile --width 3 --height 2 --spp 3)
nile_cli_test(bad.sample_spec_spp_breaks_the_bit_budget EXIT 2 STDOUT "^$"
  STDERR "^nile: error: --spp 1048576 does not fit examples/specs/defaults.nile:6:3: bit budget exceeded"
  ARGS sample examples/specs/defaults.nile --width 2 --height 1 --spp 1048576)
nile_cli_test(bad.sample_spec_passes_past_the_index EXIT 2 STDOUT "^$"
  STDERR "^nile: error: --passes 9223372036854775808: sample [0-9]+ needs more passes"
  ARGS sample examples/specs/defaults.nile --width 2 --height 1 --spp 1 --passes 9223372036854775808)
nile_cli_test(bad.sample_spec_file_is_a_directory EXIT 1 STDOUT "^$" STDERR "^examples/specs: error: cannot read the file"
  ARGS sample examples/specs --width 1 --height 1)
# nile matrices
nile_cli_test(bad.matrices_dims_negative EXIT 2 STDOUT "^$" STDERR "--dims" ARGS matrices --sequence sz --dims -1)
nile_cli_test(bad.matrices_sobol_too_many_dimensions EXIT 2 STDOUT "^$" STDERR "sobol has 3667 dimensions"
  ARGS matrices --sequence sobol --dims 3668)
nile_cli_test(bad.matrices_missing_sequence EXIT 2 STDOUT "^$" STDERR "--sequence" ARGS matrices --dims 2)
nile_cli_test(bad.matrices_sequence_is_case_sensitive EXIT 2 STDOUT "^$" STDERR "SZ" ARGS matrices --sequence SZ --dims 2)
nile_cli_test(bad.matrices_index_bits_not_a_number EXIT 2 STDOUT "^$" STDERR "--index-bits"
  ARGS matrices --sequence sz --dims 2 --index-bits abc)
# nile matrices reads its integers in decimal too.
nile_cli_test(matrices_dims_leading_zero_is_decimal EXIT 0 LINES 10 ARGS matrices --sequence sz --dims 010)
nile_cli_test(bad.matrices_dims_hex EXIT 2 STDOUT "^$" STDERR "--dims: '0x3' is not an integer"
  ARGS matrices --sequence sz --dims 0x3)
nile_cli_test(bad.matrices_dims_plus_sign EXIT 2 STDOUT "^$" STDERR "--dims: '\\+3' is not an integer"
  ARGS matrices --sequence sz --dims +3)
nile_cli_test(bad.matrices_index_bits_hex EXIT 2 STDOUT "^$" STDERR "--index-bits: '0x40' is not an integer"
  ARGS matrices --sequence sz --dims 1 --index-bits 0x40)
# General
nile_cli_test(bad.option_without_command EXIT 2 STDOUT "^$" STDERR "Usage" ARGS --bogus)
# Integers are decimal: a leading zero is not octal, a 0x prefix is not hexadecimal.
nile_cli_test(sample_leading_zero_is_decimal EXIT 0 LINES 11
  ARGS sample --baseline zsz --dims 2 --width 1 --height 1 --spp 1 --passes 010)
nile_cli_test(bad.sample_hex_width EXIT 2 STDERR "'0x2' is not an integer" ARGS sample --baseline zsz --dims 2 --width 0x2 --height 1 --spp 4)
# --padded is a spec sampler's (a baseline has no padded dimensions), its keys 64-bit integers.
nile_cli_test(bad.sample_padded_with_a_baseline EXIT 2 STDOUT "^$" STDERR "--baseline excludes --padded"
  ARGS sample --baseline zsz --dims 2 --spp 4 --width 1 --height 1 --padded 7)
nile_cli_test(bad.sample_padded_key_out_of_range EXIT 2 STDOUT "^$" STDERR "--padded: '18446744073709551616' is not an integer"
  ARGS sample examples/specs/fig1.nile --width 1 --height 1 --padded 18446744073709551616)

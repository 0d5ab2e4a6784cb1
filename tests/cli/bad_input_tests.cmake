# Bad command lines not covered by the other *_tests.cmake files (docs/BAD_INPUT.md lists them
# all): each exits 2 with a message naming the option, and prints no CSV.
# nile sample --baseline
nile_cli_test(bad.sample_spp_zero EXIT 2 STDOUT "^$" STDERR "--spp 0 must be a power of two.*Usage"
  ARGS sample --baseline zsz --width 4 --height 4 --spp 0)
nile_cli_test(bad.sample_spp_negative EXIT 2 STDOUT "^$" STDERR "'-4' is not an integer"
  ARGS sample --baseline zsz --width 4 --height 4 --spp -4)
nile_cli_test(bad.sample_seed_not_a_number EXIT 2 STDOUT "^$" STDERR "--seed"
  ARGS sample --baseline zsz --width 4 --height 4 --seed abc)
nile_cli_test(bad.sample_passes_zero EXIT 2 STDOUT "^$" STDERR "--passes"
  ARGS sample --baseline zsz --width 4 --height 4 --passes 0)
nile_cli_test(bad.sample_passes_negative EXIT 2 STDOUT "^$" STDERR "--passes"
  ARGS sample --baseline zsz --width 4 --height 4 --passes -1)
nile_cli_test(bad.sample_dims_negative EXIT 2 STDOUT "^$" STDERR "--dims"
  ARGS sample --baseline zsz --width 4 --height 4 --dims -1)
nile_cli_test(bad.sample_dims_not_a_number EXIT 2 STDOUT "^$" STDERR "--dims"
  ARGS sample --baseline zsz --width 4 --height 4 --dims x)
nile_cli_test(bad.sample_dims_overflow EXIT 2 STDOUT "^$" STDERR "--dims"
  ARGS sample --baseline zsz --width 4 --height 4 --dims 99999999999)
nile_cli_test(bad.sample_sobol_dims_beyond_the_table EXIT 2 STDOUT "^$" STDERR "sobol has 3665 dimensions"
  ARGS sample --baseline sobol --width 4 --height 4 --dims 3666)
nile_cli_test(bad.sample_width_not_an_integer EXIT 2 STDOUT "^$" STDERR "--width"
  ARGS sample --baseline zsz --width 4.5 --height 4)
nile_cli_test(bad.sample_missing_width EXIT 2 STDOUT "^$" STDERR "--width"
  ARGS sample --baseline zsz --height 4)
nile_cli_test(bad.sample_option_twice EXIT 2 STDOUT "^$" STDERR "--width"
  ARGS sample --baseline zsz --width 4 --width 5 --height 4)
nile_cli_test(bad.sample_region_three_numbers EXIT 2 STDOUT "^$" STDERR "--region"
  ARGS sample --baseline zsz --width 4 --height 4 --region 0,0,1)
nile_cli_test(bad.sample_region_five_numbers EXIT 2 STDOUT "^$" STDERR "--region"
  ARGS sample --baseline zsz --width 4 --height 4 --region 0,0,1,1,1)
nile_cli_test(bad.sample_region_not_a_number EXIT 2 STDOUT "^$" STDERR "--region"
  ARGS sample --baseline zsz --width 4 --height 4 --region a,0,1,1)
nile_cli_test(bad.sample_region_negative EXIT 2 STDOUT "^$" STDERR "--region"
  ARGS sample --baseline zsz --width 4 --height 4 --region -1,0,1,1)
nile_cli_test(bad.sample_region_empty EXIT 2 STDOUT "^$" STDERR "--region"
  ARGS sample --baseline zsz --width 4 --height 4 --region 1,1,1,2)
nile_cli_test(bad.sample_file_and_baseline EXIT 2 STDOUT "^$" STDERR "FILE excludes --baseline"
  ARGS sample --baseline zsz --width 4 --height 4 extra_argument)
nile_cli_test(bad.sample_nothing_given EXIT 2 STDOUT "^$" STDERR "Usage" ARGS sample)
# The global Sobol' index runs out first (64 - 2·16 bits of sample number): an error before any row.
nile_cli_test(bad.sample_sobol_index_exhausted EXIT 2 STDERR "beyond the 64-bit Sobol' index"
  ARGS sample --baseline sobol --dims 0 --width 65536 --height 65536 --spp 1048576 --passes 4097 --region 0,0,1,1)
# An out-of-range --seed (negative, or >= 2^64) is a bad value, not another seed.
nile_cli_test(bad.sample_seed_negative EXIT 2 STDERR "--seed"
  ARGS sample --baseline zsz --width 1 --height 1 --spp 1 --seed -1)
nile_cli_test(bad.sample_seed_too_large EXIT 2 STDERR "--seed"
  ARGS sample --baseline zsz --width 1 --height 1 --spp 1 --seed 18446744073709551616)
nile_cli_test(bad.sample_passes_not_a_number EXIT 2 STDERR "--passes"
  ARGS sample --baseline zsz --width 1 --height 1 --passes 2x)
# nile matrices
nile_cli_test(bad.matrices_dims_negative EXIT 2 STDOUT "^$" STDERR "--dims" ARGS matrices --sequence sz --dims -1)
nile_cli_test(bad.matrices_sobol_too_many_dimensions EXIT 2 STDOUT "^$" STDERR "sobol has 3667 dimensions"
  ARGS matrices --sequence sobol --dims 3668)
nile_cli_test(bad.matrices_missing_sequence EXIT 2 STDOUT "^$" STDERR "--sequence" ARGS matrices --dims 2)
nile_cli_test(bad.matrices_sequence_is_case_sensitive EXIT 2 STDOUT "^$" STDERR "SZ" ARGS matrices --sequence SZ --dims 2)
nile_cli_test(bad.matrices_index_bits_not_a_number EXIT 2 STDOUT "^$" STDERR "--index-bits"
  ARGS matrices --sequence sz --dims 2 --index-bits abc)
# General
nile_cli_test(bad.option_without_command EXIT 2 STDOUT "^$" STDERR "Usage" ARGS --bogus)
# Integers are decimal: a leading zero is not octal, a 0x prefix is not hexadecimal.
nile_cli_test(sample_leading_zero_is_decimal EXIT 0 LINES 11
  ARGS sample --baseline zsz --width 1 --height 1 --spp 1 --passes 010)
nile_cli_test(bad.sample_hex_width EXIT 2 STDERR "'0x2' is not an integer" ARGS sample --baseline zsz --width 0x2 --height 1)

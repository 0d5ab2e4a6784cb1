# nile matrices: "<d>:" then the column words, 8 hex digits each, column 0 first.
# (CMake regexes have no {n} repetition: build the patterns by repeating.)
string(REPEAT "[0-9a-f]" 8 hex8)
string(REPEAT " ${hex8}" 32 words32)
string(REPEAT " ${hex8}" 64 words64)
nile_cli_test(matrices_sz_format EXIT 0 LINES 2
  STDOUT "^0: 80000000 40000000 20000000 10000000( ${hex8})+\n1: 80000000 c0000000 a0000000 f0000000( ${hex8})+\n$"
  ARGS matrices --sequence sz --dims 2)
nile_cli_test(matrices_sz_32_columns EXIT 0 LINES 1
  STDOUT "^0:${words32}\n$"
  ARGS matrices --sequence sz --dims 1 --index-bits 32)
nile_cli_test(matrices_sz_64_columns EXIT 0 LINES 4
  STDOUT "3:${words64}\n$"
  ARGS matrices --sequence sz --dims 4 --index-bits 64)
nile_cli_test(matrices_sz_dimension_2 EXIT 0
  STDOUT "\n2: 80000000 c0000000 e0000000 70000000 48000000 8c000000 9e000000 e7000000 "
  ARGS matrices --sequence sz --dims 3)
nile_cli_test(matrices_sobol EXIT 0 LINES 3
  STDOUT "^0: 80000000 40000000.*\n1: 80000000 c0000000 a0000000 f0000000.*\n2: 80000000 c0000000 60000000 90000000"
  ARGS matrices --sequence sobol --dims 3)
nile_cli_test(matrices_all_sz_dimensions EXIT 0 LINES 256 ARGS matrices --sequence sz --dims 256)
nile_cli_test(matrices_too_many_dimensions EXIT 2 STDERR "sz has 256 dimensions.*Usage"
  ARGS matrices --sequence sz --dims 257)
nile_cli_test(matrices_unknown_sequence EXIT 2 STDERR "Usage" ARGS matrices --sequence halton --dims 2)
nile_cli_test(matrices_bad_index_bits EXIT 2 STDERR "Usage" ARGS matrices --sequence sz --dims 2 --index-bits 48)
nile_cli_test(matrices_missing_dims EXIT 2 STDERR "--dims" ARGS matrices --sequence sz)

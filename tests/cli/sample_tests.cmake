# nile sample --baseline: CSV header, one row per (pixel, sample), exit 2 on bad arguments.
nile_cli_test(sample_header_and_rows EXIT 0 LINES 25
  STDOUT "^px,py,s,film.x,film.y,d0,d1,d2\n0,0,0,[0-9.e-]+,[0-9.e-]+,[0-9.e-]+,[0-9.e-]+,[0-9.e-]+\n0,0,1,"
  ARGS sample --baseline zsz --dims 3 --width 3 --height 2 --spp 4)
nile_cli_test(sample_scanline_order EXIT 0 LINES 9
  STDOUT "\n0,0,3,[^\n]*\n1,0,0,[^\n]*\n"
  ARGS sample --baseline sobol --dims 2 --width 2 --height 1 --spp 4)
nile_cli_test(sample_passes EXIT 0 LINES 13
  STDOUT "\n0,0,11,[^\n]*\n$"
  ARGS sample --baseline zsobol --dims 2 --width 1 --height 1 --spp 4 --passes 3)
nile_cli_test(sample_region_of_a_huge_image EXIT 0 LINES 5
  STDOUT "\n65535,65535,3,[^\n]*\n$"
  ARGS sample --baseline zsz --dims 2 --width 65536 --height 65536 --spp 4 --region 65535,65535,65536,65536)
foreach(name independent stratified sobol zsobol paddedsobol zsz)
  nile_cli_test(sample_${name} EXIT 0 LINES 17 STDOUT "^px,py,s,film.x,film.y,d0,d1\n"
    ARGS sample --baseline ${name} --dims 2 --width 2 --height 2 --spp 4 --seed 3)
endforeach()
nile_cli_test(sample_spp_not_a_power_of_two EXIT 2 STDERR "power of two.*Usage"
  ARGS sample --baseline zsz --dims 2 --width 4 --height 4 --spp 12)
nile_cli_test(sample_spp_too_large EXIT 2 STDERR "power of two"
  ARGS sample --baseline zsz --dims 2 --width 4 --height 4 --spp 2097152)
nile_cli_test(sample_zero_width EXIT 2 STDERR "width" ARGS sample --baseline zsz --dims 2 --width 0 --height 4 --spp 4)
nile_cli_test(sample_oversized_image EXIT 2 STDERR "height" ARGS sample --baseline zsz --dims 2 --width 4 --height 65537 --spp 4)
nile_cli_test(sample_negative_width EXIT 2 STDERR "Usage" ARGS sample --baseline zsz --dims 2 --width -4 --height 4 --spp 4)
nile_cli_test(sample_dimensions_beyond_the_table EXIT 2 STDERR "256 dimensions"
  ARGS sample --baseline zsz --dims 257 --width 1 --height 1 --spp 1)
nile_cli_test(sample_unknown_baseline EXIT 2 STDERR "--baseline" ARGS sample --baseline halton --dims 2 --width 1 --height 1 --spp 4)
nile_cli_test(sample_missing_baseline EXIT 2 STDERR "--baseline" ARGS sample --width 1 --height 1)
nile_cli_test(sample_bad_region EXIT 2 STDERR "--region"
  ARGS sample --baseline zsz --dims 2 --width 4 --height 4 --region 2,0,1,4 --spp 4)
nile_cli_test(sample_region_outside EXIT 2 STDERR "--region"
  ARGS sample --baseline zsz --dims 2 --width 4 --height 4 --region 0,0,5,4 --spp 4)
nile_cli_test(sample_too_many_passes EXIT 2 STDERR "passes"
  ARGS sample --baseline zsz --dims 2 --width 65536 --height 65536 --spp 1048576 --passes 4097 --region 0,0,1,1)
nile_cli_test(sample_unknown_option EXIT 2 STDERR "--frobnicate" ARGS sample --baseline zsz --dims 2 --width 1 --height 1 --frobnicate --spp 4)

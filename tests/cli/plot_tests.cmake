# nile plot: a whole SVG with one point per sample drawn for every example spec and every
# baseline, a PNG where rsvg-convert is found, the paper's Fig. 1 and Fig. 3 claims as counts of
# empty cells, and its bad command lines (docs/BAD_INPUT.md).
set(plot_out ${CMAKE_CURRENT_BINARY_DIR}/plot)
file(MAKE_DIRECTORY ${plot_out})
find_program(NILE_RSVG_CONVERT rsvg-convert)
if(NOT NILE_RSVG_CONVERT)
  message(STATUS "nile: rsvg-convert not found (Debian package librsvg2-bin): the PNG tests of nile plot are left out")
endif()

# nile_plot_test(<name> OUT <file> ARGS <args>... [SAMPLE_ARGS <args>... | PAIRS n] [MIN_BYTES n] [EMPTY n] [FILM])
# (plot_picture.cmake says what each checks)
function(nile_plot_test name)
  cmake_parse_arguments(PARSE_ARGV 1 arg "FILM" "OUT;MIN_BYTES;EMPTY;PAIRS" "ARGS;SAMPLE_ARGS")
  if(arg_OUT MATCHES "\\.png$" AND NOT NILE_RSVG_CONVERT)
    return()
  endif()
  if(NOT arg_MIN_BYTES)
    set(arg_MIN_BYTES 1000)
  endif()
  set(extra "")
  if(DEFINED arg_EMPTY)
    list(APPEND extra -DEMPTY=${arg_EMPTY})
  endif()
  if(arg_PAIRS)
    list(APPEND extra -DPAIRS=${arg_PAIRS})
  endif()
  if(arg_FILM)
    list(APPEND extra -DFILM=ON)
  endif()
  add_test(NAME cli.plot.${name}
    COMMAND ${CMAKE_COMMAND} -DNILE=$<TARGET_FILE:nile_cli> "-DARGS=${arg_ARGS}" "-DSAMPLE_ARGS=${arg_SAMPLE_ARGS}"
            -DOUT=${plot_out}/${arg_OUT} -DMIN_BYTES=${arg_MIN_BYTES} ${extra}
            -P ${CMAKE_CURRENT_SOURCE_DIR}/plot_picture.cmake
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
endfunction()

# SVGs at the spec's 4 x 4 pixels and spp; PNGs, whose conversion takes longer, of one pixel.
# sobol.nile's 1024 spp in 103 views would be 1.7 million points, past what a picture takes
# (exit 2): 64 spp.
set(fig1 examples/specs/fig1.nile)
file(GLOB plot_specs CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/examples/specs/*.nile)
foreach(spec IN LISTS plot_specs)
  get_filename_component(stem ${spec} NAME_WE)
  set(spp "")
  if(stem STREQUAL "sobol")
    set(spp --spp 64)
  endif()
  nile_plot_test(spec_${stem}_svg OUT spec_${stem}.svg ARGS ${spec} ${spp} SAMPLE_ARGS ${spec} --width 4 --height 4 ${spp})
  nile_plot_test(spec_${stem}_png OUT spec_${stem}.png ARGS ${spec} ${spp} --region 0,0,1,1)
endforeach()
# The spec's default 4 x 4 pixels at 16 spp: every subspace of Fig. 1's sampler fills its pixel's
# 16 cells (paper Fig. 1), and over the block each pair of its eight elements takes all 16 x 16
# combinations.
nile_plot_test(fig1_fills_every_cell OUT fig1_cells.svg EMPTY 0 ARGS ${fig1}
  SAMPLE_ARGS ${fig1} --width 4 --height 4)
set(fig1_elements a b c d e time g h)
foreach(first IN LISTS fig1_elements)
  list(REMOVE_AT fig1_elements 0)
  foreach(second IN LISTS fig1_elements)
    nile_plot_test(fig1_pair_${first}_${second}_takes_every_combination OUT fig1_pair_${first}_${second}.svg EMPTY 0
      ARGS ${fig1} --pairs ${first},${second} PAIRS 256)
  endforeach()
endforeach()

# At odd m the cells are those of level m - 1 (plot_geometry.hpp), two samples each; one sample
# fills a single cell.
nile_plot_test(fig1_odd_spp_fills_every_cell OUT fig1_8spp.svg EMPTY 0 ARGS ${fig1} --spp 8
  SAMPLE_ARGS ${fig1} --width 4 --height 4 --spp 8)
nile_plot_test(fig1_one_spp OUT fig1_1spp.svg EMPTY 0 ARGS ${fig1} --spp 1
  SAMPLE_ARGS ${fig1} --width 4 --height 4 --spp 1)
nile_plot_test(fig1_film OUT fig1_film.svg EMPTY 0 FILM ARGS ${fig1} --film
  SAMPLE_ARGS ${fig1} --width 4 --height 4)

foreach(baseline independent stratified sobol owensobol zsobol paddedsobol zsz)
  foreach(format svg png)
    nile_plot_test(baseline_${baseline}_${format} OUT baseline_${baseline}.${format} ARGS --baseline ${baseline} --dims 5
      SAMPLE_ARGS --baseline ${baseline} --dims 5 --width 4 --height 4 --spp 16)
  endforeach()
endforeach()
# Global Sobol' (paper Fig. 3): its sixth pair, Sobol' dimensions (12, 13), leaves half of the
# pixels' cells empty, 128 of 16 x 16.
nile_plot_test(sobol_sixth_pair_leaves_half_empty OUT sobol_sixth_pair.svg EMPTY 128
  ARGS --baseline sobol --dims 12 --subspace d10_d11
  SAMPLE_ARGS --baseline sobol --dims 1 --width 4 --height 4 --spp 16)
nile_plot_test(sobol_film OUT sobol_film.svg FILM ARGS --baseline sobol --film
  SAMPLE_ARGS --baseline sobol --dims 0 --width 4 --height 4 --spp 16)

# Bad command lines: exit 2, the message naming the option or the choices, then usage.
set(no_picture ${plot_out}/not_written.svg)
nile_cli_test(plot.bad_no_out EXIT 2 STDERR "--out is required.*Usage: nile plot" ARGS plot ${fig1})
nile_cli_test(plot.bad_nothing_to_plot EXIT 2 STDERR "give a spec FILE or --baseline NAME --dims D" ARGS plot --out ${no_picture})
nile_cli_test(plot.bad_picture_format EXIT 2 STDERR "--out picture.jpg: the picture's name must end in .svg or .png"
  ARGS plot ${fig1} --out picture.jpg)
nile_cli_test(plot.bad_unknown_subspace EXIT 2
  STDERR "--subspace: no subspace 'bsdf2' \\(choices: a, b, c, d, e, time, g, h, bsdf, bounce\\[0\\.\\.15\\], glossy\\[0\\.\\.3\\]\\).*Usage"
  ARGS plot ${fig1} --subspace bsdf2 --out ${no_picture})
nile_cli_test(plot.bad_unknown_baseline_subspace EXIT 2 STDERR "no subspace 'd1_d2' \\(choices: d0_d1, d2_d3, d4\\)"
  ARGS plot --baseline sobol --dims 5 --subspace d1_d2 --out ${no_picture})
nile_cli_test(plot.bad_pairs_one_name EXIT 2 STDERR "--pairs 'a' must be two subspaces A,B" ARGS plot ${fig1} --pairs a --out ${no_picture})
nile_cli_test(plot.bad_pairs_unknown EXIT 2 STDERR "--pairs: no subspace 'z' \\(choices: a, b," ARGS plot ${fig1} --pairs a,z --out ${no_picture})
nile_cli_test(plot.bad_pairs_array EXIT 2 STDERR "'bounce' is an array: name one of its elements"
  ARGS plot ${fig1} --pairs bounce,a --out ${no_picture})
nile_cli_test(plot.bad_subspace_and_pairs EXIT 2 STDERR "--subspace excludes --pairs"
  ARGS plot ${fig1} --subspace a --pairs a,b --out ${no_picture})
nile_cli_test(plot.bad_film_and_subspace EXIT 2 STDERR "excludes" ARGS plot ${fig1} --film --subspace a --out ${no_picture})
nile_cli_test(plot.bad_region_outside EXIT 2 STDERR "--region X0,Y0,X1,Y1 needs X0 < X1 <= width and Y0 < Y1 <= height \\(4 x 4\\)"
  ARGS plot ${fig1} --region 0,0,5,4 --out ${no_picture})
nile_cli_test(plot.bad_region_text EXIT 2 STDERR "--region '0,0,a,4' must be four decimal integers"
  ARGS plot ${fig1} --region 0,0,a,4 --out ${no_picture})
nile_cli_test(plot.bad_spp EXIT 2 STDERR "--spp 12 must be a power of two" ARGS plot ${fig1} --spp 12 --out ${no_picture})
nile_cli_test(plot.bad_too_many_points EXIT 2 STDERR "would draw 638976 points, more than 262144"
  ARGS plot ${fig1} --spp 256 --width 8 --height 8 --out ${no_picture})
nile_cli_test(plot.bad_too_many_combinations EXIT 2 STDERR "would draw 1048576 combinations, more than 262144"
  ARGS plot ${fig1} --spp 1024 --region 0,0,1,1 --pairs a,b --out ${no_picture})
nile_cli_test(plot.bad_baseline_without_dims EXIT 2 STDERR "--baseline zsz needs --dims D" ARGS plot --baseline zsz --out ${no_picture})
nile_cli_test(plot.bad_baseline_dims_beyond EXIT 2 STDERR "--dims 4096: baseline zsz has 256 dimensions"
  ARGS plot --baseline zsz --dims 4096 --out ${no_picture})
nile_cli_test(plot.bad_unknown_baseline EXIT 2 STDERR "--baseline" ARGS plot --baseline halton --dims 2 --out ${no_picture})
# Problems with the input or the output: exit 1.
nile_cli_test(plot.missing_file EXIT 1 STDERR "no/such.nile" ARGS plot no/such.nile --out ${no_picture})
nile_cli_test(plot.bad_spec EXIT 1 STDERR "^tests/specs/invalid/unknown_element.nile:[0-9]+:[0-9]+: error: "
  ARGS plot tests/specs/invalid/unknown_element.nile --out ${no_picture})
nile_cli_test(plot.unwritable_picture EXIT 1 STDERR "nile: error writing .*no/such/folder/p.svg"
  ARGS plot ${fig1} --out ${plot_out}/no/such/folder/p.svg)
# A PNG without rsvg-convert on PATH (PATH an empty folder): exit 1 saying what to install, at
# once (before any sampling), and no picture.
add_test(NAME cli.plot.png_without_rsvg_convert
  COMMAND ${CMAKE_COMMAND} -DNILE=$<TARGET_FILE:nile_cli> -DSPEC=${fig1} -DOUT=${plot_out}/no_converter
          -P ${CMAKE_CURRENT_SOURCE_DIR}/plot_no_converter.cmake
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})

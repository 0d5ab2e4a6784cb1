# Hard cases through the command line: 1 x 1, 1 x N and N x 1 images, spot pixels at the far end
# of a 65536-long side, spp 1, every Sobol' matrix with 64 columns. (The values themselves are
# checked against the API by cli_agreement_test.cpp.)
nile_cli_test(hard.sample_one_pixel_one_sample EXIT 0 LINES 2
  STDOUT "^px,py,s,film.x,film.y,d0\n0,0,0,[0-9.e-]+,[0-9.e-]+,[0-9.e-]+\n$"
  ARGS sample --baseline zsz --dims 1 --width 1 --height 1 --spp 1)
nile_cli_test(hard.sample_no_dimensions EXIT 0 LINES 3 STDOUT "^px,py,s,film.x,film.y\n0,0,0,[0-9.e-]+,[0-9.e-]+\n0,0,1,"
  ARGS sample --baseline zsz --dims 0 --width 1 --height 1 --spp 2)
nile_cli_test(hard.sample_last_pixel_of_a_row_image EXIT 0 LINES 3 STDOUT "\n65534,0,0,[^\n]*\n65535,0,0,[^\n]*\n$"
  ARGS sample --baseline zsz --dims 2 --width 65536 --height 1 --spp 1 --region 65534,0,65536,1)
nile_cli_test(hard.sample_last_pixel_of_a_column_image EXIT 0 LINES 3 STDOUT "\n0,65535,0,[^\n]*\n0,65535,1,[^\n]*\n$"
  ARGS sample --baseline sobol --dims 2 --width 1 --height 65536 --spp 2 --region 0,65535,1,65536)
nile_cli_test(hard.sample_non_power_of_two_image EXIT 0 LINES 73 STDOUT "\n6,4,6,[^\n]*\n6,4,7,[^\n]*\n$"
  ARGS sample --baseline paddedsobol --dims 2 --width 7 --height 5 --spp 2 --passes 4 --region 4,2,7,5)
string(REPEAT " [0-9a-f]+" 64 any64)
nile_cli_test(hard.matrices_all_sobol_dimensions_64_columns EXIT 0 LINES 3667 STDOUT "\n3666:${any64}\n$"
  ARGS matrices --sequence sobol --dims 3667 --index-bits 64)

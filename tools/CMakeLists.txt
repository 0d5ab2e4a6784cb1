# Developer tools that write the project's data tables, or measure what the docs quote. The slow
# ones are not part of the default build: build and run one by name when its table or figure is
# to be regenerated (the command is in the table's header, or beside the figure).
add_executable(nile_bn_optimiser EXCLUDE_FROM_ALL bn_optimiser.cpp)
target_link_libraries(nile_bn_optimiser PRIVATE nile_warnings)
target_compile_features(nile_bn_optimiser PRIVATE cxx_std_20)
# Prints SZ band factors that lower how many cross-band pairs share columns (docs/REFERENCE.md,
# "Where to put coupled subspaces"); writes no table.
add_executable(nile_sz_band_search EXCLUDE_FROM_ALL sz_band_search.cpp)
target_link_libraries(nile_sz_band_search PRIVATE nile::nile nile_warnings)
# The measurements and plots of docs/CHOOSING.md (scripts/make-choosing-plots). Built with
# everything, since a test runs it; it borrows nile eval's plot styles and its way of running
# gnuplot, so it needs the tool's sources.
if(TARGET nile_runtime AND TARGET nile_cli)
  add_executable(nile_choosing choosing/main.cpp ${PROJECT_SOURCE_DIR}/dsl/cli/eval_plots.cpp
                               ${PROJECT_SOURCE_DIR}/dsl/cli/external_program.cpp)
  target_include_directories(nile_choosing PRIVATE ${PROJECT_SOURCE_DIR}/dsl/cli ${PROJECT_SOURCE_DIR}/dsl/eval)
  target_link_libraries(nile_choosing PRIVATE nile::runtime nile_warnings)
endif()
# Writes the SZ matrices' columns that code on a GPU reads (include/nile/sequence/data/sz_columns.hpp).
add_executable(nile_sz_columns EXCLUDE_FROM_ALL sz_columns.cpp)
target_link_libraries(nile_sz_columns PRIVATE nile::nile nile_warnings)

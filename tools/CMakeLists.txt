# Developer tools that write the project's data tables, or measure what the docs quote. Not part
# of the default build: build and run one by name when its table or figure is to be regenerated
# (the command is in the table's header, or beside the figure).
add_executable(nile_bn_optimiser EXCLUDE_FROM_ALL bn_optimiser.cpp)
target_link_libraries(nile_bn_optimiser PRIVATE nile_warnings)
target_compile_features(nile_bn_optimiser PRIVATE cxx_std_20)
# Prints SZ band factors that lower how many cross-band pairs share columns (docs/REFERENCE.md,
# "Where to put coupled subspaces"); writes no table.
add_executable(nile_sz_band_search EXCLUDE_FROM_ALL sz_band_search.cpp)
target_link_libraries(nile_sz_band_search PRIVATE nile::nile nile_warnings)

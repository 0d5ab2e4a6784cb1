# Developer tools that write the project's data tables. Not part of the default build: build and
# run one by name when its table is to be regenerated (the command is in the table's header).
add_executable(nile_bn_optimiser EXCLUDE_FROM_ALL bn_optimiser.cpp)
target_link_libraries(nile_bn_optimiser PRIVATE nile_warnings)
target_compile_features(nile_bn_optimiser PRIVATE cxx_std_20)

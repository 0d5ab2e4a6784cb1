# libFuzzer targets (clang only; NILE_FUZZ=ON). The runtime's sources (and, for the CLI target, the
# CLI's) are compiled into each target so that they are instrumented for coverage too. Run them
# with scripts/fuzz.
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "NILE_FUZZ needs clang (libFuzzer)")
endif()
file(GLOB nile_fuzz_runtime_sources CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/dsl/runtime/*.cpp)

function(nile_add_fuzz_target name)
  add_executable(${name} ${ARGN} ${nile_fuzz_runtime_sources})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/dsl/include)
  target_link_libraries(${name} PRIVATE nile::nile nile_warnings)
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined)
endfunction()

# Both spec parsers on the same bytes (differential).
nile_add_fuzz_target(nile_spec_parsers_fuzz spec_parsers_fuzz.cpp)

# The dynamic sampler on fuzzed specs.
nile_add_fuzz_target(nile_dynamic_sampler_fuzz dynamic_sampler_fuzz.cpp)

# The command line, unchanged: its sources are built into the target with the tool's `main`
# renamed (on that file only), so the fuzzer calls it in-process like a shell would. `nile eval`
# is left out (cli_fuzz.cpp stands in for it): it renders scenes for minutes and writes reports.
find_package(CLI11 REQUIRED)
file(GLOB nile_fuzz_cli_sources CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/dsl/cli/*.cpp)
list(FILTER nile_fuzz_cli_sources EXCLUDE REGEX "/eval\\.cpp$")
nile_add_fuzz_target(nile_cli_fuzz cli_fuzz.cpp ${nile_fuzz_cli_sources})
target_include_directories(nile_cli_fuzz PRIVATE ${PROJECT_SOURCE_DIR}/dsl/cli ${PROJECT_SOURCE_DIR}/dsl/eval)
target_link_libraries(nile_cli_fuzz PRIVATE CLI11::CLI11)
target_compile_definitions(nile_cli_fuzz PRIVATE NILE_VERSION="${PROJECT_VERSION}")
set_source_files_properties(${PROJECT_SOURCE_DIR}/dsl/cli/main.cpp PROPERTIES COMPILE_DEFINITIONS main=nile_main)

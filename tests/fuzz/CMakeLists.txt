# libFuzzer targets (clang only; NILE_FUZZ=ON). The runtime's sources are compiled into the target
# so that the X3 parser is instrumented for coverage too. Run with scripts/fuzz-spec-parsers.
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "NILE_FUZZ needs clang (libFuzzer)")
endif()
file(GLOB nile_fuzz_runtime_sources CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/dsl/runtime/*.cpp)
add_executable(nile_spec_parsers_fuzz spec_parsers_fuzz.cpp ${nile_fuzz_runtime_sources})
target_include_directories(nile_spec_parsers_fuzz PRIVATE ${PROJECT_SOURCE_DIR}/dsl/include)
target_link_libraries(nile_spec_parsers_fuzz PRIVATE nile::nile nile_warnings)
target_compile_options(nile_spec_parsers_fuzz PRIVATE -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all)
target_link_options(nile_spec_parsers_fuzz PRIVATE -fsanitize=fuzzer,address,undefined)

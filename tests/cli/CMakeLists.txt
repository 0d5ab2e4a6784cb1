# Command-line tests: run the nile tool, check its exit code and what it prints.
# Each *_tests.cmake file in this folder registers tests with nile_cli_test().
#
# nile_cli_test(<name> EXIT <code> [STDOUT <regex>] [STDERR <regex>] [LINES <n>] [STDOUT_FILE <path>]
#               [TIMEOUT <seconds>] ARGS <args>...)
#   LINES: the exact number of lines stdout must have; STDOUT_FILE: where stdout goes instead;
#   TIMEOUT: how long the command may run.
function(nile_cli_test name)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "EXIT;STDOUT;STDERR;LINES;STDOUT_FILE;TIMEOUT" "ARGS")
  add_test(NAME cli.${name}
    COMMAND ${CMAKE_COMMAND}
      -DNILE=$<TARGET_FILE:nile_cli>
      "-DARGS=${arg_ARGS}"
      -DEXPECT_EXIT=${arg_EXIT}
      "-DEXPECT_STDOUT=${arg_STDOUT}"
      "-DEXPECT_STDERR=${arg_STDERR}"
      "-DEXPECT_LINES=${arg_LINES}"
      "-DSTDOUT_FILE=${arg_STDOUT_FILE}"
      "-DTIMEOUT=${arg_TIMEOUT}"
      -P ${CMAKE_CURRENT_SOURCE_DIR}/run_cli.cmake
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
endfunction()

file(GLOB cli_test_files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_tests.cmake)
foreach(file IN LISTS cli_test_files)
  include(${file})
endforeach()

# Generated headers that must compile (under -std=gnu++20, CMake's default, where `linux` is a
# macro): building them is the test. Their samplers have names close to the ones nile refuses
# (the library's namespace, std, a type of std, a predefined macro in another case or with more).
nile_add_sampler(nile_named_spec SPEC specs/nile.nile)
set(generated_header_specs nile_named_spec)
foreach(name std size_t Linux unix_time)
  nile_add_sampler(nile_${name}_named_spec SPEC specs/names/${name}.nile)
  list(APPEND generated_header_specs nile_${name}_named_spec)
endforeach()
add_library(nile_generated_header_test OBJECT generated_header.cpp)
target_link_libraries(nile_generated_header_test PRIVATE ${generated_header_specs} nile_warnings)

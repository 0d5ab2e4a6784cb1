# nile compile FILE -o OUT.hpp [--name NAME] (DESIGN §7, §8): the header nile_add_sampler uses.
# Written to /dev/stdout so the tests can read it; the examples and tests/consumer compile it.

# The file's text goes in unchanged from its first byte, so diagnostics keep the file's lines.
nile_cli_test(compile.header EXIT 0
  STDOUT "#include <nile/nile.hpp>\n\nnamespace nile_specs {.*inline constexpr ::nile::fixed_string fig1_text = R\"nile\\(# The eight-element sampler.*\n}\n\\)nile\";\n.*using fig1 = ::nile::sampler<fig1_text>;\n.*template <class\\.\\.\\. Binds>\nusing fig1_with = ::nile::sampler<fig1_text, Binds\\.\\.\\.>;\n"
  ARGS compile examples/specs/fig1.nile -o /dev/stdout)
# The Sobol' table is outside <nile/nile.hpp>: the header of a spec that uses it includes it, and
# only such a header (compile.header's fig1 goes from <nile/nile.hpp> straight to the namespace).
nile_cli_test(compile.sobol_spec_includes_the_sobol_table EXIT 0
  STDOUT "#include <nile/nile.hpp>\n#include <nile/sequence/sobol.hpp>\n\nnamespace nile_specs {"
  ARGS compile examples/specs/sobol.nile --name sobol_demo -o /dev/stdout)
nile_cli_test(compile.name_option EXIT 0
  STDOUT "using deep = ::nile::sampler<deep_text>;"
  ARGS compile examples/specs/deep_nesting.nile --name deep -o /dev/stdout)
nile_cli_test(compile.raw_delimiter EXIT 0
  STDOUT "raw_delimiter_text = R\"nile0\\(# This comment holds \\)nile\".*\\)nile0\";\n"
  ARGS compile tests/cli/specs/raw_delimiter.nile -o /dev/stdout)
# ... from its first byte after a UTF-8 byte order mark, which the constexpr parser would reject.
nile_cli_test(compile.byte_order_mark EXIT 0
  STDOUT "bom_text = R\"nile\\(# Saved with a UTF-8 byte order mark"
  ARGS compile tests/cli/specs/byte_order_mark.nile --name bom -o /dev/stdout)

# The header's name is the file's stem unless --name says otherwise; it must be the sampler's.
nile_cli_test(compile.stem_is_not_the_sampler_name EXIT 1 STDOUT "^$"
  STDERR "^examples/specs/deep_nesting\\.nile:2:9: error: sampler name 'deep' is not 'deep_nesting', the name of the header \\(the file's stem, or --name\\)\nsampler deep {\n        \\^\n$"
  ARGS compile examples/specs/deep_nesting.nile -o /dev/stdout)
nile_cli_test(compile.name_is_not_the_sampler_name EXIT 1 STDOUT "^$"
  STDERR "^examples/specs/fig1\\.nile:3:9: error: sampler name 'fig1' is not 'other'"
  ARGS compile examples/specs/fig1.nile --name other -o /dev/stdout)

nile_cli_test(compile.bad_spec EXIT 1 STDOUT "^$"
  STDERR "^tests/specs/invalid/unknown_element\\.nile:3:24: error: unknown element 'strat': did you mean 'start'\\?"
  ARGS compile tests/specs/invalid/unknown_element.nile -o /dev/stdout)
nile_cli_test(compile.missing_file EXIT 1
  STDERR "^tests/specs/no_such_file\\.nile: error: cannot read the file\n$"
  ARGS compile tests/specs/no_such_file.nile -o /dev/stdout)
nile_cli_test(compile.unwritable_output EXIT 1
  STDERR "^nile: error writing tests/no_such_folder/fig1\\.hpp: No such file or directory\n$"
  ARGS compile examples/specs/fig1.nile -o tests/no_such_folder/fig1.hpp)
nile_cli_test(compile.no_output EXIT 2 STDERR "--output is required"
  ARGS compile examples/specs/fig1.nile)

# An output that is the input, by any path, is refused (it used to replace the spec with its header).
add_test(NAME cli.compile.output_is_the_input
  COMMAND ${CMAKE_COMMAND} -DNILE=$<TARGET_FILE:nile_cli> -DSPEC=${PROJECT_SOURCE_DIR}/examples/specs/fig1.nile
    -DWORK=${CMAKE_CURRENT_BINARY_DIR}/output_is_the_input -P ${CMAKE_CURRENT_SOURCE_DIR}/compile_output_is_input.cmake)

# A sampler name becomes a C++ identifier in the header (nile_specs::NAME, NAME_text, NAME_with):
# names that a compiler or a standard header defines as macros, and identifiers reserved to the
# implementation, are spec errors at the name, so a bad name stops the build before any C++ is
# compiled (`linux` and `unix` under -std=gnu++20 used to pass, then break the header). The
# compiler's own predefined macros are asked of the compiler that builds these tests.
execute_process(COMMAND ${CMAKE_CXX_COMPILER} -std=gnu++20 -dM -E -x c++ /dev/null
  OUTPUT_VARIABLE predefined RESULT_VARIABLE predefined_status)
if(NOT predefined_status EQUAL 0)
  message(FATAL_ERROR "${CMAKE_CXX_COMPILER} -dM -E failed: the predefined-macro tests need it")
endif()
string(REGEX MATCHALL "#define [A-Za-z][A-Za-z0-9_]*[ (]" predefined "${predefined}")
list(TRANSFORM predefined REPLACE "^#define ([A-Za-z0-9_]*).$" "\\1")
set(reserved_names_dir ${CMAKE_CURRENT_BINARY_DIR}/reserved_names)
file(MAKE_DIRECTORY ${reserved_names_dir})
set(reserved_names linux unix i386 NULL errno EOF assert offsetof setjmp va_arg stdin stdout stderr
  EXIT_SUCCESS RAND_MAX INT_MAX UINT64_C SIGINT LC_ALL math_errhandling _Upper double__underscore
  trailing_ ${predefined})
list(REMOVE_DUPLICATES reserved_names)
foreach(name IN LISTS reserved_names)
  file(WRITE ${reserved_names_dir}/${name}.nile "sampler ${name} {\n  dim 0 = start;\n}\n")
  nile_cli_test(compile.reserved_sampler_name_${name} EXIT 1 STDOUT "^$"
    STDERR "^[^\n]*/${name}\\.nile:1:9: error: sampler name is a C\\+\\+ macro or reserved identifier\nsampler ${name} {\n        \\^\n$"
    ARGS compile ${reserved_names_dir}/${name}.nile -o /dev/stdout)
endforeach()
add_test(NAME cli.compile.file_name_is_escaped_in_the_header
  COMMAND ${CMAKE_COMMAND} -DNILE=$<TARGET_FILE:nile_cli> -DSPEC=${PROJECT_SOURCE_DIR}/examples/specs/fig1.nile
    -DWORK=${CMAKE_CURRENT_BINARY_DIR}/file_name_is_escaped -P ${CMAKE_CURRENT_SOURCE_DIR}/compile_file_name_escaped.cmake)

# Programs that must not compile, each with the diagnostic it must produce (notes/dsl.md §5.3).
# Every <case>.fail.cpp starts with `// NILE_EXPECT: <regex>` (and may go on with
# `// NILE_EXPECT_NOT: <regex>`, output the diagnostic must not hold) and gives two tests:
#   compile_fail.<case>.fail     building it prints the regex (the exit code is ignored: a build
#                                that succeeds prints nothing that matches, so it fails);
#   compile_fail.<case>.control  built with NILE_COMPILE_FAIL_CONTROL (the nearest valid spec) it
#                                must compile, so a typo cannot pass as the expected error.
# Both build in this build tree, so they hold one lock: concurrent builds of one tree break.
function(nile_add_compile_fail_test source)
  get_filename_component(name ${source} NAME_WE)
  file(STRINGS ${source} expect LIMIT_COUNT 1 REGEX "^// NILE_EXPECT: ")
  string(REGEX REPLACE "^// NILE_EXPECT: " "" expect "${expect}")
  if(NOT expect)
    message(FATAL_ERROR "${source}: the first line must be // NILE_EXPECT: <regex>")
  endif()
  foreach(variant fail control)
    set(target nile_compile_fail_${name}_${variant})
    add_library(${target} OBJECT EXCLUDE_FROM_ALL ${source})
    target_link_libraries(${target} PRIVATE nile::nile)
    if(variant STREQUAL "control")
      target_compile_definitions(${target} PRIVATE NILE_COMPILE_FAIL_CONTROL)
    endif()
    add_test(NAME compile_fail.${name}.${variant}
      COMMAND ${CMAKE_COMMAND} --build ${CMAKE_BINARY_DIR} --target ${target} --config $<CONFIG>)
    set_tests_properties(compile_fail.${name}.${variant} PROPERTIES
      RESOURCE_LOCK nile_build_tree LABELS compile_fail)
  endforeach()
  set_tests_properties(compile_fail.${name}.fail PROPERTIES PASS_REGULAR_EXPRESSION "${expect}")
  file(STRINGS ${source} reject LIMIT_COUNT 1 REGEX "^// NILE_EXPECT_NOT: ")
  if(reject)
    string(REGEX REPLACE "^// NILE_EXPECT_NOT: " "" reject "${reject}")
    set_tests_properties(compile_fail.${name}.fail PROPERTIES FAIL_REGULAR_EXPRESSION "${reject}")
  endif()
endfunction()

file(GLOB compile_fail_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.fail.cpp)
foreach(source IN LISTS compile_fail_sources)
  nile_add_compile_fail_test(${source})
endforeach()

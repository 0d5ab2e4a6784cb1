# nile_add_sampler(<target> SPEC <file> [NAME <name>])  (DESIGN §7)
#
# An INTERFACE library whose header <nile_specs/NAME.hpp> defines nile_specs::NAME (the typed
# sampler of the spec file), NAME_text and NAME_with<binds...>. NAME defaults to the file's stem and
# must be the spec's sampler name. The header is written by `nile compile` at build time, so a bad
# spec fails the build with FILE:LINE:COL before any C++ is compiled, and an edited spec is
# compiled again. The tool is the target nile::cli: built in the same tree under add_subdirectory,
# imported from the package under find_package.
function(nile_add_sampler target)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "SPEC;NAME" "")
  if(arg_UNPARSED_ARGUMENTS)
    message(FATAL_ERROR "nile_add_sampler(${target}): unexpected arguments: ${arg_UNPARSED_ARGUMENTS}")
  endif()
  if(NOT arg_SPEC)
    message(FATAL_ERROR "nile_add_sampler(${target}): SPEC <file> is required")
  endif()
  if(NOT TARGET nile::cli)
    message(FATAL_ERROR "nile_add_sampler(${target}): needs the nile tool (target nile::cli); "
                        "configure nile with NILE_BUILD_CLI=ON")
  endif()
  get_filename_component(spec "${arg_SPEC}" ABSOLUTE BASE_DIR "${CMAKE_CURRENT_SOURCE_DIR}")
  set(name "${arg_NAME}")
  if(NOT name)
    get_filename_component(name "${spec}" NAME_WLE)
  endif()

  # An alias is not a name add_custom_command resolves everywhere: use the target it stands for.
  get_target_property(tool nile::cli ALIASED_TARGET)
  if(NOT tool)
    set(tool nile::cli)
  endif()

  set(include_dir "${CMAKE_CURRENT_BINARY_DIR}/${target}_include")
  set(header "${include_dir}/nile_specs/${name}.hpp")
  # Makefile generators do not create a custom command's output folder; Ninja does.
  add_custom_command(OUTPUT "${header}"
    COMMAND "${CMAKE_COMMAND}" -E make_directory "${include_dir}/nile_specs"
    COMMAND ${tool} compile "${spec}" -o "${header}" --name "${name}"
    DEPENDS "${spec}" ${tool}
    COMMENT "nile compile ${arg_SPEC} -> <nile_specs/${name}.hpp>"
    VERBATIM)
  # Custom-command outputs are visible in their own directory only; the target carries the order
  # dependency to consumers anywhere.
  add_custom_target(${target}_generate DEPENDS "${header}")

  add_library(${target} INTERFACE)
  target_include_directories(${target} INTERFACE "${include_dir}")
  target_link_libraries(${target} INTERFACE nile::nile)
  add_dependencies(${target} ${target}_generate)
endfunction()

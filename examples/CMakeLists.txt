# One small program per idea; each is built by the default build and run as a test.
#
# nile_add_example(<name> [LINK <targets>...] [ARGS <args>...] [PASS <regex>])
#   examples/<name>.cpp as example_<name>, run as test example.<name> with ARGS. PASS: a regex its
#   output must match instead of the exit code (a failing example does not print it).
function(nile_add_example name)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "PASS" "LINK;ARGS")
  add_executable(example_${name} ${name}.cpp)
  target_link_libraries(example_${name} PRIVATE nile::nile nile_warnings ${arg_LINK})
  if(NILE_BUILD_TESTS)
    add_test(NAME example.${name} COMMAND example_${name} ${arg_ARGS})
    if(arg_PASS)
      set_tests_properties(example.${name} PROPERTIES PASS_REGULAR_EXPRESSION "${arg_PASS}")
    endif()
  endif()
endfunction()

nile_add_example(constexpr_spec)
nile_add_example(custom_element)
nile_add_example(integrator)
nile_add_example(sequential)
if(TARGET nile_runtime)
  nile_add_example(load_spec LINK nile::runtime ARGS ${CMAKE_CURRENT_SOURCE_DIR}/specs/tutorial.nile
    PASS "scatter\\[3\\] +[0-9.]+ [0-9.]+\nrr\\[0\\] +[0-9.]+ [0-9.]+ [0-9.]+\n")
endif()
if(TARGET nile::cli)
  nile_add_sampler(fig1_spec SPEC specs/fig1.nile)
  nile_add_example(spec_file LINK fig1_spec)
  # The Fig. 1 sampler in a CUDA kernel, built by nvcc with a user's flags (cmake/cuda.cmake); its
  # test is skipped (exit 77) where there is no GPU.
  if(NILE_BUILD_CUDA)
    get_target_property(fig1_spec_include fig1_spec INTERFACE_INCLUDE_DIRECTORIES)
    file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/cuda)
    set(cuda_example ${CMAKE_CURRENT_BINARY_DIR}/cuda/fill_samples)
    nile_nvcc(${cuda_example} SOURCE cuda/fill_samples.cu INCLUDES ${fig1_spec_include} FLAGS ${nile_cuda_arch}
              DEPENDS fig1_spec_generate)
    add_custom_target(example_cuda_fill_samples ALL DEPENDS ${cuda_example})
    if(NILE_BUILD_TESTS)
      add_test(NAME example.cuda_fill_samples COMMAND ${cuda_example})
      set_tests_properties(example.cuda_fill_samples PROPERTIES LABELS gpu SKIP_RETURN_CODE 77)
    endif()
  endif()
endif()

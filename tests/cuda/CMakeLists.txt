# The typed sampler in device code (docs/GPU.md).
#   build of gpu_values.cu    the compile-only test: every example spec's sampler in device code,
#                             with exactly the flags a user needs (cmake/cuda.cmake)
#   cuda.device_code          its PTX (kept by nvcc) holds each kernel's stores and no trap
#   build of bind_on_device.cu  compile-only: a sampler with a user's element (nile::bind) in a kernel
#   cuda.sobol_on_device.fail a `sequence sobol` sampler in device code fails with its message
#   gpu.values                on a GPU, every value equals the CPU's; skipped (exit 77) without one
set(generated ${CMAKE_CURRENT_BINARY_DIR}/../generated)
set(keep ${CMAKE_CURRENT_BINARY_DIR}/gpu_values.keep)
file(MAKE_DIRECTORY ${keep})
set(object ${CMAKE_CURRENT_BINARY_DIR}/gpu_values.o)
nile_nvcc(${object} SOURCE gpu_values.cu OBJECT INCLUDES ${generated}
          FLAGS ${nile_cuda_arch} --keep --keep-dir ${keep})

if(NILE_CUDART_STATIC)
  add_executable(nile_gpu_values_test gpu_values_test.cpp ${object})
  target_include_directories(nile_gpu_values_test PRIVATE ${generated})
  find_package(Threads REQUIRED)
  target_link_libraries(nile_gpu_values_test PRIVATE nile::nile nile_warnings ${NILE_CUDART_STATIC} Threads::Threads
                        ${CMAKE_DL_LIBS} rt)
  add_test(NAME gpu.values COMMAND nile_gpu_values_test)
  set_tests_properties(gpu.values PROPERTIES LABELS gpu SKIP_RETURN_CODE 77 TIMEOUT 900)
else()
  message(STATUS "nile: no libcudart_static beside ${NILE_NVCC}: gpu.values is left out (NILE_CUDART_STATIC)")
  add_custom_target(nile_gpu_values_object ALL DEPENDS ${object}) # still the compile-only test
endif()

set(bind_object ${CMAKE_CURRENT_BINARY_DIR}/bind_on_device.o)
nile_nvcc(${bind_object} SOURCE bind_on_device.cu OBJECT FLAGS ${nile_cuda_arch})
add_custom_target(nile_cuda_bind_on_device ALL DEPENDS ${bind_object})

add_test(NAME cuda.device_code COMMAND ${CMAKE_COMMAND} -DKEEP=${keep} -P ${CMAKE_CURRENT_SOURCE_DIR}/check_ptx.cmake)

set(sobol_object ${CMAKE_CURRENT_BINARY_DIR}/sobol_on_device.o)
nile_nvcc(${sobol_object} SOURCE sobol_on_device.fail.cu OBJECT)
add_custom_target(nile_cuda_sobol_on_device DEPENDS ${sobol_object})
set_target_properties(nile_cuda_sobol_on_device PROPERTIES EXCLUDE_FROM_ALL ON)
add_test(NAME cuda.sobol_on_device.fail
         COMMAND ${CMAKE_COMMAND} --build ${CMAKE_BINARY_DIR} --target nile_cuda_sobol_on_device --config $<CONFIG>)
set_tests_properties(cuda.sobol_on_device.fail PROPERTIES
  PASS_REGULAR_EXPRESSION "on a GPU a sampler's sequence is SZ" RESOURCE_LOCK nile_build_tree LABELS compile_fail)

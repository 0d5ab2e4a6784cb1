# Google Benchmark programs, one per layer (bench/<layer>_bench.cpp), and the plain programs whose
# instructions scripts/count-instructions counts. The former switch themselves off when Google
# Benchmark is not installed.
foreach(program fig1_parts fig1_batch)
  add_executable(nile_${program} instruction_count/${program}.cpp)
  target_link_libraries(nile_${program} PRIVATE nile::nile nile_warnings)
endforeach()
if(TARGET nile_runtime) # the dynamic sampler's program needs its loader
  add_executable(nile_fig1_dynamic instruction_count/fig1_dynamic.cpp)
  target_link_libraries(nile_fig1_dynamic PRIVATE nile::runtime nile_warnings)
endif()

# The GPU benchmark of docs/GPU.md (scripts/gpu-check runs it): nvcc's flags for a user, plus
# -DNDEBUG (the device's range checks are debug builds' asserts) and NILE_CUDA_ARCH.
if(NILE_BUILD_CUDA AND TARGET nile::cli)
  nile_add_sampler(nile_gpu_bench_fig1 SPEC ${PROJECT_SOURCE_DIR}/examples/specs/fig1.nile)
  get_target_property(gpu_bench_include nile_gpu_bench_fig1 INTERFACE_INCLUDE_DIRECTORIES)
  file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/cuda)
  set(gpu_bench ${CMAKE_CURRENT_BINARY_DIR}/cuda/gpu_bench)
  nile_nvcc(${gpu_bench} SOURCE cuda/gpu_bench.cu INCLUDES ${gpu_bench_include} FLAGS -DNDEBUG ${nile_cuda_arch}
            DEPENDS nile_gpu_bench_fig1_generate)
  add_custom_target(nile_gpu_bench ALL DEPENDS ${gpu_bench})
endif()

find_package(benchmark QUIET)
if(NOT benchmark_FOUND)
  message(STATUS "nile: Google Benchmark not found, bench/ is skipped")
  return()
endif()
file(GLOB bench_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_bench.cpp)
foreach(source IN LISTS bench_sources)
  get_filename_component(name ${source} NAME_WE)
  add_executable(nile_${name} ${source})
  target_link_libraries(nile_${name} PRIVATE nile::nile nile_warnings benchmark::benchmark_main)
endforeach()
if(TARGET nile_runtime)
  target_link_libraries(nile_sampler_bench PRIVATE nile::runtime) # the dynamic sampler's loader
endif()

# Google Benchmark programs, one per layer (bench/<layer>_bench.cpp), and the plain program whose
# instructions scripts/count-instructions counts. The former switch themselves off when Google
# Benchmark is not installed.
add_executable(nile_fig1_parts instruction_count/fig1_parts.cpp)
target_link_libraries(nile_fig1_parts PRIVATE nile::nile nile_warnings)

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

# Google Benchmark programs, one per layer (bench/<layer>_bench.cpp), and the plain programs whose
# instructions scripts/count-instructions counts. The former switch themselves off when Google
# Benchmark is not installed.
foreach(program fig1_parts fig1_batch)
  add_executable(nile_${program} instruction_count/${program}.cpp)
  target_link_libraries(nile_${program} PRIVATE nile::nile nile_warnings)
endforeach()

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

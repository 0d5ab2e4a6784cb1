find_package(GTest REQUIRED)
include(GoogleTest)

# Tests mirror headers: tests/unit/<layer>/<idea>_test.cpp for include/nile/<layer>/<idea>.hpp,
# and tests/properties/<claim>_test.cpp for the paper's claims. Each folder is one executable, so a
# layer's tests build and run on their own; new files are picked up at the next configure.
set(nile_runtime_test_folders nile_runtime_tests nile_sampler_tests)
function(nile_add_test_folder name folder)
  file(GLOB_RECURSE sources CONFIGURE_DEPENDS ${folder}/*_test.cpp)
  if(NOT sources)
    return()
  endif()
  add_executable(${name} ${sources})
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(${name} PRIVATE nile::nile nile_warnings GTest::gtest_main)
  # Only the folders that test the text front end pay for building the X3 parser.
  if(TARGET nile_runtime AND name IN_LIST nile_runtime_test_folders)
    target_link_libraries(${name} PRIVATE nile::runtime)
  endif()
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endfunction()

file(GLOB unit_layers LIST_DIRECTORIES true CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/unit/*)
foreach(layer_dir IN LISTS unit_layers)
  if(IS_DIRECTORY ${layer_dir})
    get_filename_component(layer ${layer_dir} NAME)
    nile_add_test_folder(nile_${layer}_tests ${layer_dir})
  endif()
endforeach()
nile_add_test_folder(nile_property_tests ${CMAKE_CURRENT_SOURCE_DIR}/properties)

# Translation units that are lists of static_asserts: building them is the test.
file(GLOB static_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/static/*.cpp)
if(static_sources)
  add_library(nile_static_tests OBJECT ${static_sources})
  target_link_libraries(nile_static_tests PRIVATE nile::nile nile_warnings)
endif()

if(NILE_BUILD_CLI AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/cli/CMakeLists.txt)
  add_subdirectory(cli)
endif()

# Programs that must not compile, each with the diagnostic it must produce.
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/compile_fail/CMakeLists.txt)
  add_subdirectory(compile_fail)
endif()

# Fuzz targets (clang, libFuzzer).
if(NILE_FUZZ)
  add_subdirectory(fuzz)
endif()

cmake_minimum_required(VERSION 3.25)

# A build in the source tree would scatter CMake's files among the sources.
if(CMAKE_SOURCE_DIR STREQUAL CMAKE_BINARY_DIR)
  message(FATAL_ERROR "nile: build outside the source tree, e.g. cmake --preset default (into build/), "
                      "and remove the CMakeCache.txt and CMakeFiles/ this attempt left here")
endif()

project(nile VERSION 0.1.0 DESCRIPTION "NILE samplers: nested low-dimensional elements driven by SZ" LANGUAGES CXX)

option(NILE_BUILD_CLI "Build the nile command-line tool" ON)
option(NILE_BUILD_TESTS "Build the test suite" ${PROJECT_IS_TOP_LEVEL})
option(NILE_BUILD_BENCHMARKS "Build the Google Benchmark programs" ${PROJECT_IS_TOP_LEVEL})
option(NILE_BUILD_EXAMPLES "Build the examples" ${PROJECT_IS_TOP_LEVEL})
option(NILE_FUZZ "Build libFuzzer targets (clang only)" OFF)
option(NILE_INSTALL "Generate the install rules and the CMake package" ${PROJECT_IS_TOP_LEVEL})

if(PROJECT_IS_TOP_LEVEL AND NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

find_package(Boost 1.81 REQUIRED)
include(GNUInstallDirs)

# nile::nile — the header-only library.
add_library(nile INTERFACE)
add_library(nile::nile ALIAS nile)
target_include_directories(nile INTERFACE
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(nile INTERFACE cxx_std_20)
target_link_libraries(nile INTERFACE Boost::headers)

# Warnings for the project's own targets; -Werror comes only from the CI preset.
add_library(nile_warnings INTERFACE)
target_compile_options(nile_warnings INTERFACE
  $<$<CXX_COMPILER_ID:GNU,Clang>:-Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wsign-conversion>)

add_subdirectory(dsl)
include(cmake/cuda.cmake) # nvcc, for the CUDA example, tests and benchmark: NILE_BUILD_CUDA
include(dsl/python/python.cmake)
add_subdirectory(tools) # data-table generators and measurements of the docs

if(NILE_INSTALL)
  include(cmake/install.cmake)
endif()

if(NILE_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

if(NILE_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()

if(NILE_BUILD_EXAMPLES)
  add_subdirectory(examples)
endif()

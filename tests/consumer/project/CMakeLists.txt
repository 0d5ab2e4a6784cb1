# A renderer project that uses nile the two supported ways: NILE_SOURCE_DIR set takes nile in with
# add_subdirectory, otherwise find_package finds its installed package (CMAKE_PREFIX_PATH).
cmake_minimum_required(VERSION 3.25)
project(nile_consumer LANGUAGES CXX)

option(CONSUMER_BROKEN_SPEC "Also build against a bad spec file (the build must fail)" OFF)

if(NILE_SOURCE_DIR)
  add_subdirectory(${NILE_SOURCE_DIR} nile)
else()
  find_package(nile 0.1 CONFIG REQUIRED)
endif()

nile_add_sampler(consumer_spec SPEC specs/consumer.nile)
add_executable(consumer consumer.cpp)
target_link_libraries(consumer PRIVATE consumer_spec nile::runtime)
target_compile_definitions(consumer PRIVATE CONSUMER_SPEC_FILE="${CMAKE_CURRENT_SOURCE_DIR}/specs/consumer.nile")

if(CONSUMER_BROKEN_SPEC)
  nile_add_sampler(broken_spec SPEC specs/broken.nile)
  add_executable(broken broken.cpp)
  target_link_libraries(broken PRIVATE broken_spec)
endif()

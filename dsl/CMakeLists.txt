# The text front end: the Spirit X3 spec parser and dynamic sampler (nile::runtime) and the nile
# command-line tool, and the CMake module that turns spec files into headers with it.
include(${CMAKE_CURRENT_SOURCE_DIR}/cmake/NileAddSampler.cmake)

file(GLOB nile_runtime_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/runtime/*.cpp)
if(nile_runtime_sources)
  add_library(nile_runtime STATIC ${nile_runtime_sources})
  add_library(nile::runtime ALIAS nile_runtime)
  target_include_directories(nile_runtime PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  # The warning flags are the project's own: BUILD_INTERFACE keeps them out of the exported target.
  target_link_libraries(nile_runtime PUBLIC nile::nile PRIVATE $<BUILD_INTERFACE:nile_warnings>)
  set_target_properties(nile_runtime PROPERTIES EXPORT_NAME runtime)
endif()

if(NILE_BUILD_CLI)
  find_package(CLI11 REQUIRED)
  file(GLOB nile_cli_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp)
  add_executable(nile_cli ${nile_cli_sources})
  set_target_properties(nile_cli PROPERTIES OUTPUT_NAME nile EXPORT_NAME cli)
  add_executable(nile::cli ALIAS nile_cli)
  target_link_libraries(nile_cli PRIVATE nile::nile nile_warnings CLI11::CLI11)
  target_compile_definitions(nile_cli PRIVATE NILE_VERSION="${PROJECT_VERSION}")
  if(TARGET nile_runtime)
    target_link_libraries(nile_cli PRIVATE nile::runtime)
  endif()
endif()

if(TARGET nile_cli)
  include(${CMAKE_CURRENT_SOURCE_DIR}/eval/eval.cmake) # nile eval: built-in scenes, OpenMP
endif()

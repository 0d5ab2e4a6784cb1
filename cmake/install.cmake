# Install rules and the CMake package: find_package(nile CONFIG) gives nile::nile, nile::runtime,
# nile::cli and nile_add_sampler. Destinations are GNUInstallDirs-relative, so the package can be
# moved to another prefix. The CLI links nile_runtime statically and needs no RPATH to run there.
include(CMakePackageConfigHelpers)

set(nile_cmake_dir ${CMAKE_INSTALL_LIBDIR}/cmake/nile)

# The headers of both halves, the data tables under nile/element/data among them.
install(DIRECTORY include/ dsl/include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})

set(nile_installed_targets nile)
foreach(target IN ITEMS nile_runtime nile_cli)
  if(TARGET ${target})
    list(APPEND nile_installed_targets ${target})
  endif()
endforeach()
install(TARGETS ${nile_installed_targets} EXPORT nile-targets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(EXPORT nile-targets NAMESPACE nile:: DESTINATION ${nile_cmake_dir})

configure_package_config_file(cmake/nile-config.cmake.in ${PROJECT_BINARY_DIR}/nile-config.cmake
  INSTALL_DESTINATION ${nile_cmake_dir})
# 0.x: a minor release may change the API.
write_basic_package_version_file(${PROJECT_BINARY_DIR}/nile-config-version.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES
  ${PROJECT_BINARY_DIR}/nile-config.cmake
  ${PROJECT_BINARY_DIR}/nile-config-version.cmake
  dsl/cmake/NileAddSampler.cmake
  DESTINATION ${nile_cmake_dir})

# Typed, dynamic and CLI samplers agree bit for bit on every example spec: a gtest
# compiles each examples/specs/*.nile into a typed sampler (from the header tests/CMakeLists.txt
# generates), loads the same file into a dynamic one, runs `nile sample` on it (the tool's path is
# compiled in) and compares every printed value with printf("%.9g") of the API's floats.
add_executable(nile_spec_agreement_tests ${CMAKE_CURRENT_LIST_DIR}/spec_agreement_test.cpp)
target_include_directories(nile_spec_agreement_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_include_directories(nile_spec_agreement_tests PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/../generated)
target_link_libraries(nile_spec_agreement_tests PRIVATE nile::nile nile::runtime nile_warnings GTest::gtest_main)
target_compile_definitions(nile_spec_agreement_tests PRIVATE NILE_CLI_PATH="$<TARGET_FILE:nile_cli>")
add_dependencies(nile_spec_agreement_tests nile_cli)
gtest_discover_tests(nile_spec_agreement_tests TEST_PREFIX cli. DISCOVERY_TIMEOUT 60)

# CLI versus API (DESIGN §8): `nile sample --baseline` prints, for every value, exactly
# printf("%.9g", double(nile::to_unit_float(v))) of the value the C++ API returns. A gtest runs the
# built tool (its path is compiled in) and recomputes every row through the API.
add_executable(nile_cli_agreement_tests ${CMAKE_CURRENT_LIST_DIR}/cli_agreement_test.cpp)
target_include_directories(nile_cli_agreement_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(nile_cli_agreement_tests PRIVATE nile::nile nile_warnings GTest::gtest_main)
target_compile_definitions(nile_cli_agreement_tests PRIVATE NILE_CLI_PATH="$<TARGET_FILE:nile_cli>")
add_dependencies(nile_cli_agreement_tests nile_cli)
gtest_discover_tests(nile_cli_agreement_tests TEST_PREFIX cli. DISCOVERY_TIMEOUT 60)

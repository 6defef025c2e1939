add_executable(apps_tests
  cli_test.cpp
)
target_link_libraries(apps_tests PRIVATE nlohmann_json::nlohmann_json Catch2::Catch2WithMain)
target_compile_definitions(apps_tests PRIVATE
  DUET_BINARY="$<TARGET_FILE:duet>"
  DUET_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/examples"
  DUET_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/core/data")
add_dependencies(apps_tests duet)
duet_target_warnings(apps_tests)
catch_discover_tests(apps_tests TEST_PREFIX "apps:" PROPERTIES LABELS "apps")

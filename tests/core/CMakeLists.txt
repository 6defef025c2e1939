add_executable(core_tests
  matching_test.cpp
)
target_link_libraries(core_tests PRIVATE duet_core Catch2::Catch2WithMain)
target_compile_definitions(core_tests PRIVATE DUET_DATA_DIR="${DUET_DATA_DIR}")
duet_target_warnings(core_tests)
catch_discover_tests(core_tests TEST_PREFIX "core:" PROPERTIES LABELS "core")

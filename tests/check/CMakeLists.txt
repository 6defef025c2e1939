# Plan checker tests (duet check). The checker is tested on plans built here, never on
# plans of duet_planners: the tests link the checker and the scene only.
add_executable(check_tests
  kuka_check_test.cpp
  schedule_check_test.cpp
)
target_include_directories(check_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/scene)
target_link_libraries(check_tests PRIVATE duet_check duet_scene Catch2::Catch2WithMain)
duet_target_warnings(check_tests)
catch_discover_tests(check_tests EXTRA_ARGS -w NoTests TEST_PREFIX "check:" PROPERTIES LABELS "check")

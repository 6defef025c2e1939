add_executable(core_tests
  matching_test.cpp
  plan_cost_test.cpp
  io_test.cpp
  generator_test.cpp
  kuka_model_test.cpp
  kuka_check_test.cpp
  rearrangement_test.cpp
  rearrangement_milp_test.cpp
  termination_test.cpp
)
target_link_libraries(core_tests PRIVATE duet_core duet_check Catch2::Catch2WithMain)
target_compile_definitions(core_tests PRIVATE DUET_DATA_DIR="${DUET_DATA_DIR}"
  DUET_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
duet_target_warnings(core_tests)
# Everything but the long sweeps tagged [full] (label core), and those (labels core-full;full).
catch_discover_tests(core_tests TEST_SPEC "~[full]" TEST_PREFIX "core:" PROPERTIES LABELS "core")
catch_discover_tests(core_tests TEST_SPEC "[full]" TEST_PREFIX "core-full:" PROPERTIES LABELS "core-full;full" TIMEOUT 1800)

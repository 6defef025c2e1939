# core_tests: the model, file formats, generators and matching, on duet_core alone (no
# geometry, scene or checker: core knows none of them, DESIGN §2).
add_executable(core_tests
  matching_test.cpp
  sparse_matching_test.cpp
  plan_cost_test.cpp
  io_test.cpp
  generator_test.cpp
  kuka_model_test.cpp
  termination_test.cpp
  duration_test.cpp
)
target_link_libraries(core_tests PRIVATE duet_core Catch2::Catch2WithMain)
target_compile_definitions(core_tests PRIVATE DUET_DATA_DIR="${DUET_DATA_DIR}"
  DUET_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
duet_target_warnings(core_tests)
catch_discover_tests(core_tests EXTRA_ARGS -w NoTests TEST_PREFIX "core:" PROPERTIES LABELS "core")

# rearrangement_tests: the task-level methods of core (TOM, MILP, exhaustive, lazy
# evaluation, tour solver) on small test oracles. Every solved plan also goes through
# the independent plan checker (rearrangement_test_util.h), hence the link to
# duet_check, which core_tests must not have. Same test names and labels as core's.
# Everything but the long sweeps tagged [full] (label core), and those (labels core-full;full).
add_executable(rearrangement_tests
  rearrangement_test.cpp
  rearrangement_milp_test.cpp
  rearrangement_bound_test.cpp
  exhaustive_tree_test.cpp
)
target_link_libraries(rearrangement_tests PRIVATE duet_core duet_check Catch2::Catch2WithMain)
duet_target_warnings(rearrangement_tests)
catch_discover_tests(rearrangement_tests EXTRA_ARGS -w NoTests TEST_SPEC "~[full]" TEST_PREFIX "core:" PROPERTIES LABELS "core")
catch_discover_tests(rearrangement_tests EXTRA_ARGS -w NoTests TEST_SPEC "[full]" TEST_PREFIX "core-full:" PROPERTIES LABELS "core-full;full"
  TIMEOUT 1800)

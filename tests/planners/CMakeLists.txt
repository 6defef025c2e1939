# Planner tests (two-disc coordination, the picker and Kuka MotionOracles, PRM*, dRRT*).
# Plans are verified with the independent checker (duet_check); the tests may link it,
# the library duet_planners may not.
add_executable(planners_tests
  two_disc_coordination_test.cpp
  disc_pair_motion_test.cpp
  picker_oracle_test.cpp
  drrt_test.cpp
  picker_drrt_test.cpp
  kuka_oracle_test.cpp
  planner_termination_test.cpp
  smoothing_test.cpp
  parallel_queries_test.cpp
)
target_link_libraries(planners_tests PRIVATE duet_planners duet_scene duet_check Catch2::Catch2WithMain)
target_compile_definitions(planners_tests PRIVATE DUET_DATA_DIR="${DUET_DATA_DIR}" DUET_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
duet_target_warnings(planners_tests)
catch_discover_tests(planners_tests EXTRA_ARGS -w NoTests TEST_PREFIX "planners:" PROPERTIES LABELS "planners")

add_executable(geometry_tests
  polygon_test.cpp
  free_space_test.cpp
  closest_approach_test.cpp
  kuka_arm_test.cpp
  arm_collision_test.cpp
)
target_link_libraries(geometry_tests PRIVATE duet_geometry Catch2::Catch2WithMain)
target_compile_definitions(geometry_tests PRIVATE DUET_DATA_DIR="${DUET_DATA_DIR}")
duet_target_warnings(geometry_tests)
catch_discover_tests(geometry_tests EXTRA_ARGS -w NoTests TEST_PREFIX "geometry:" PROPERTIES LABELS "geometry")

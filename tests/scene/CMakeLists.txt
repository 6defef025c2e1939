# Scene tests: the problem as geometry (Kuka scene, picker reachability, obstacle
# polygons) and the complete reader with the geometric problem validation.
add_executable(scene_tests
  problem_validation_test.cpp
  kuka_scene_test.cpp
  picker_generator_test.cpp
)
target_link_libraries(scene_tests PRIVATE duet_scene Catch2::Catch2WithMain)
target_compile_definitions(scene_tests PRIVATE DUET_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/examples")
duet_target_warnings(scene_tests)
catch_discover_tests(scene_tests EXTRA_ARGS -w NoTests TEST_PREFIX "scene:" PROPERTIES LABELS "scene")

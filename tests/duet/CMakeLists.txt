# The library facade (duet/duet.h): solve / compare against what the command printed,
# the registry against docs/methods.md, progress reports and the termination condition.
add_executable(duet_tests
  facade_test.cpp
  facade_termination_test.cpp
  enum_names_test.cpp
  kuka_render_test.cpp
)
# enum_names_test.cpp reads the name tables of every module's printed enums.
target_link_libraries(duet_tests PRIVATE duet_facade duet_planners duet_geometry Catch2::Catch2WithMain)
target_compile_definitions(duet_tests PRIVATE
  DUET_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/examples"
  DUET_DOCS_DIR="${PROJECT_SOURCE_DIR}/docs")
duet_target_warnings(duet_tests)
catch_discover_tests(duet_tests EXTRA_ARGS -w NoTests TEST_PREFIX "duet:" PROPERTIES LABELS "duet")

# docs/library.md's example, run where examples/ is the bundled folder.
add_executable(duet_library_example library_example.cpp)
target_link_libraries(duet_library_example PRIVATE duet::duet)
duet_target_warnings(duet_library_example)
file(CREATE_LINK ${PROJECT_SOURCE_DIR}/examples ${CMAKE_CURRENT_BINARY_DIR}/examples SYMBOLIC)
add_test(NAME duet:library-example COMMAND duet_library_example WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(duet:library-example PROPERTIES LABELS "duet")

# The code style of .clang-format, enforced: CI fails when a C++ file differs from it.
add_test(NAME format:clang-format COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_format.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(format:clang-format PROPERTIES LABELS "format")

# The Python module's tests (pytest, Debian python3-pytest), one ctest per test file
# (label python), run by the interpreter the module is built for, with the package of
# this build tree on PYTHONPATH.
set(DUET_PYTHON_TEST_ENV
  "PYTHONPATH=${CMAKE_BINARY_DIR}/python"
  "DUET_CLI=$<TARGET_FILE:duet>"
  "DUET_SOURCE_DIR=${PROJECT_SOURCE_DIR}"
  "DUET_BUILD_DIR=${CMAKE_BINARY_DIR}"
  "DUET_DATA_DIR=${DUET_DATA_DIR}"
  "MPLBACKEND=Agg"
  "PYTHONDONTWRITEBYTECODE=1")
file(GLOB DUET_PYTHON_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.py)
foreach(file IN LISTS DUET_PYTHON_TESTS)
  get_filename_component(name ${file} NAME_WE)
  add_test(NAME python:${name}
    COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${file}
    WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
  set_tests_properties(python:${name} PROPERTIES LABELS python TIMEOUT 600
    ENVIRONMENT "${DUET_PYTHON_TEST_ENV}")
endforeach()

# The README's sentence, verbatim: from the repository root, with the PYTHONPATH the
# README exports, `python3` (whichever is first on PATH) prints the command's cost.
add_test(NAME python:readme-command
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/readme_command.sh ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR} $<TARGET_FILE:duet>)
set_tests_properties(python:readme-command PROPERTIES LABELS python TIMEOUT 120)

# After `cmake --install` into a temporary prefix, Debian's python3 imports the installed
# package with PYTHONPATH=<prefix>/lib/python3/dist-packages (docs/python.md).
add_test(NAME python:install
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install_check.sh ${CMAKE_BINARY_DIR} ${PROJECT_SOURCE_DIR}
          ${Python3_EXECUTABLE} ${DUET_PYTHON_INSTALL_DIR})
set_tests_properties(python:install PROPERTIES LABELS "python;install" TIMEOUT 600)

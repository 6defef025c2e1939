add_executable(apps_tests
  cli_test.cpp
  lp_cli_test.cpp
  solve_test.cpp
  smooth_cli_test.cpp
  kuka_cli_test.cpp
  interrupt_cli_test.cpp
  status_line_test.cpp
  ${PROJECT_SOURCE_DIR}/apps/status_line.cpp
  interrupt_test.cpp
  hostile_input_test.cpp
  numeric_option_test.cpp
  determinism_test.cpp
  milp_tsp_cli_test.cpp
)
# status_line.cpp is compiled in to test its formatting (apps/status_line.h).
target_include_directories(apps_tests PRIVATE ${PROJECT_SOURCE_DIR}/apps)
target_link_libraries(apps_tests PRIVATE duet_facade fmt::fmt nlohmann_json::nlohmann_json Catch2::Catch2WithMain)
target_compile_definitions(apps_tests PRIVATE
  DUET_BINARY="$<TARGET_FILE:duet>"
  DUET_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/examples"
  DUET_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/core/data"
  DUET_DATA_DIR="${DUET_DATA_DIR}")
add_dependencies(apps_tests duet)
duet_target_warnings(apps_tests)
catch_discover_tests(apps_tests EXTRA_ARGS -w NoTests TEST_PREFIX "apps:" PROPERTIES LABELS "apps" ${DUET_DATA_TEST_PROPERTIES})

# The bundled examples and the golden file against docs/duet.schema.json (skipped
# when python3 or its jsonschema module is missing).
# Debian's interpreter: it sees python3-jsonschema (the pyenv python3 first on PATH does not).
find_program(DUET_PYTHON3 python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(NOT DUET_PYTHON3)
  find_program(DUET_PYTHON3 python3)
endif()
if(DUET_PYTHON3)
  file(GLOB duet_schema_files ${PROJECT_SOURCE_DIR}/examples/*.json ${PROJECT_SOURCE_DIR}/tests/core/data/*.json)
  add_test(NAME apps:schema:examples
    COMMAND ${DUET_PYTHON3} ${PROJECT_SOURCE_DIR}/scripts/validate-schema.py ${PROJECT_SOURCE_DIR}/docs/duet.schema.json
            ${duet_schema_files})
  set_tests_properties(apps:schema:examples PROPERTIES LABELS "apps" SKIP_RETURN_CODE 77)
endif()

# duet render: the SVG parses as XML and has one motion path per arm per operation;
# the HTML holds it and no external asset (tests/apps/check_render.py).
if(DUET_PYTHON3)
  add_test(NAME apps:render:svg-html
    COMMAND ${DUET_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/check_render.py $<TARGET_FILE:duet> ${PROJECT_SOURCE_DIR}/examples)
  set_tests_properties(apps:render:svg-html PROPERTIES LABELS "apps")
endif()

# duet render on a Kuka plan in headless chromium: the screenshot is not blank and the
# arms are drawn where the kinematics puts them (tests/apps/check_kuka_render.py; a few
# seconds alone, up to a minute in a loaded parallel run; skipped when /usr/bin/chromium is
# missing). Label "browser": ctest -L browser.
if(DUET_PYTHON3)
  add_test(NAME apps:render:kuka-browser
    COMMAND ${DUET_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/check_kuka_render.py $<TARGET_FILE:duet>
            ${PROJECT_SOURCE_DIR}/examples/kuka-4.json ${PROJECT_SOURCE_DIR}/examples/kuka-4.solution.json
            /usr/bin/chromium)
  set_tests_properties(apps:render:kuka-browser PROPERTIES LABELS "browser" SKIP_RETURN_CODE 77 TIMEOUT 300)
endif()

# duet bench: shard union = unsharded run, kill -9 and resume, checker verdicts and
# optimality across methods, plots written (tests/apps/bench_cli_test.py).
if(DUET_PYTHON3)
  add_test(NAME apps:bench:cli
    COMMAND ${DUET_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/bench_cli_test.py $<TARGET_FILE:duet>
            ${PROJECT_SOURCE_DIR}/bench/plot_bench.py)
  set_tests_properties(apps:bench:cli PROPERTIES LABELS "apps")
endif()

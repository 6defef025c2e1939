# Test suites, one folder per module. Tests that read ../shared/data get the
# path through DUET_DATA_DIR and skip with a message where it is absent.
# Their ctest entries carry these properties: the test ends with code 77 when the data is
# missing and ctest reports it as skipped (tests/support/shared_data.h; CI=true fails).
set(DUET_DATA_TEST_PROPERTIES ENVIRONMENT "DUET_TEST_SKIP_CODE=77" SKIP_RETURN_CODE 77)
add_subdirectory(base)
add_subdirectory(milp)
add_subdirectory(core)
add_subdirectory(geometry)
add_subdirectory(scene)
add_subdirectory(check)
add_subdirectory(planners)
add_subdirectory(duet)
add_subdirectory(apps)
add_subdirectory(layering)
add_subdirectory(install)
if(DUET_PYTHON_ENABLED)
  add_subdirectory(python)
endif()
add_subdirectory(format)
add_subdirectory(fuzz)

# No ctest entry may pass without running a test case (tests/ctest/check_entries.py).
# (DUET_PYTHON3: found by tests/layering.)
if(DUET_PYTHON3)
  add_test(NAME "ctest:entries-run-tests"
    COMMAND ${DUET_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/ctest/check_entries.py ${CMAKE_BINARY_DIR} ${CMAKE_CTEST_COMMAND})
  set_tests_properties("ctest:entries-run-tests" PROPERTIES LABELS "ctest")
endif()

# The command tours of README.md and docs/*.md, run and compared (tests/docs/check_tours.py).
if(DUET_PYTHON3)
  add_test(NAME "docs:tours"
    COMMAND ${DUET_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/docs/check_tours.py ${PROJECT_SOURCE_DIR} $<TARGET_FILE:duet> ${CMAKE_BINARY_DIR})
  set_tests_properties("docs:tours" PROPERTIES LABELS "docs" TIMEOUT 900)
endif()

# What the sanitizer stage of CI builds and runs (make asan, docs/reliability.md): base,
# the LP/MILP/TSP engine with its readers, the core model with its JSON readers, cost,
# matching and tours, and the fuzz regression inputs. These need no geometry library; the suites
# that do (geometry, scene, check, planners, facade, command) are left to the normal
# stage, which keeps the sanitized build small enough for CI's time budget.
add_custom_target(sanitizer_suite)
add_dependencies(sanitizer_suite base_tests milp_tests tsp_tests mip_tests core_tests)
foreach(t fuzz_mps_fixed fuzz_mps_free fuzz_tsplib fuzz_problem fuzz_solution)
  if(TARGET ${t}_replay)
    add_dependencies(sanitizer_suite ${t}_replay)
  endif()
endforeach()

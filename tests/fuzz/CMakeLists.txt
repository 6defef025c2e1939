# Regression inputs of the fuzz targets (fuzz/, docs/reliability.md): every finding that
# was fixed is kept in tests/fuzz/TARGET/ and replayed here through the target's own
# code (fuzz/TARGET.cpp) with a plain main (fuzz/replay_main.cpp), in every build (also
# the sanitizer stage). A target's folder may also hold inputs that never failed.
set(DUET_FUZZ_SOURCE ${PROJECT_SOURCE_DIR}/fuzz)
function(duet_fuzz_replay target)
  if(NOT IS_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/${target})
    return()
  endif()
  add_executable(${target}_replay ${DUET_FUZZ_SOURCE}/${target}.cpp ${DUET_FUZZ_SOURCE}/replay_main.cpp)
  target_link_libraries(${target}_replay PRIVATE ${ARGN})
  duet_target_warnings(${target}_replay)
  add_test(NAME "fuzz-regression:${target}" COMMAND ${target}_replay ${CMAKE_CURRENT_SOURCE_DIR}/${target})
  set_tests_properties("fuzz-regression:${target}" PROPERTIES LABELS "fuzz")
endfunction()

duet_fuzz_replay(fuzz_mps_fixed duet_milp)
duet_fuzz_replay(fuzz_mps_free duet_milp)
duet_fuzz_replay(fuzz_tsplib duet_milp)
duet_fuzz_replay(fuzz_problem duet_scene duet_core)
duet_fuzz_replay(fuzz_solution duet_check duet_scene duet_core)
if(TARGET fuzz_solution_replay)
  target_compile_definitions(fuzz_solution_replay PRIVATE
    DUET_FUZZ_PROBLEM="${PROJECT_SOURCE_DIR}/examples/picker-10-polygons.json")
endif()

# libFuzzer targets for every reader (docs/reliability.md). Configure a separate build
# tree with clang, e.g.
#   CC=clang CXX=clang++ cmake -S . -B build-fuzz -DDUET_FUZZ=ON -DDUET_BUILD_TESTS=OFF \
#     -DDUET_BUILD_BENCH=OFF -DDUET_PYTHON=OFF
# The whole project is then compiled with -fsanitize=fuzzer-no-link,address,undefined (top
# CMakeLists.txt); these programs link libFuzzer's main. `make fuzz` runs each one.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "DUET_FUZZ=ON needs clang (libFuzzer): CC=clang CXX=clang++")
endif()

function(duet_fuzz_target name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE ${ARGN})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  duet_target_warnings(${name})
endfunction()

duet_fuzz_target(fuzz_mps_fixed duet_milp)
duet_fuzz_target(fuzz_mps_free duet_milp)
duet_fuzz_target(fuzz_tsplib duet_milp)
duet_fuzz_target(fuzz_problem duet_scene duet_core)
duet_fuzz_target(fuzz_solution duet_check duet_scene duet_core)
target_compile_definitions(fuzz_solution PRIVATE
  DUET_FUZZ_PROBLEM="${CMAKE_SOURCE_DIR}/examples/picker-10-polygons.json")

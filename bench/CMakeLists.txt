# Benchmark programs (see docs/benchmarks.md). Peers (CLP, CBC, GLPK, HiGHS) are
# run as external processes by the scripts here, never linked.

add_executable(duet_bench_tsp_heuristic tsp_heuristic_bench.cpp)
target_link_libraries(duet_bench_tsp_heuristic PRIVATE duet_milp)
target_compile_definitions(duet_bench_tsp_heuristic PRIVATE DUET_DATA_DIR="${DUET_DATA_DIR}"
  DUET_BENCH_VERSION="${PROJECT_VERSION}")
duet_target_warnings(duet_bench_tsp_heuristic)

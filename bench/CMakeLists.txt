# Benchmark programs (see docs/benchmarks.md). Peers (CLP, CBC, GLPK, HiGHS) are
# run as external processes by the scripts here, never linked.

add_executable(duet_bench_tsp_heuristic tsp_heuristic_bench.cpp)
target_link_libraries(duet_bench_tsp_heuristic PRIVATE duet_milp)
target_compile_definitions(duet_bench_tsp_heuristic PRIVATE DUET_DATA_DIR="${DUET_DATA_DIR}"
  DUET_BENCH_VERSION="${PROJECT_VERSION}")
duet_target_warnings(duet_bench_tsp_heuristic)

add_executable(theory_check theory_check.cpp)
target_link_libraries(theory_check PRIVATE duet_core)
duet_target_warnings(theory_check)
if(DUET_BUILD_TESTS)
  # Paper Lemma 5 / Theorem 2 figures (0.663, 0.636) within 0.01: an independent reference.
  add_test(NAME bench:theory_check COMMAND theory_check --samples 200000 --verify --csv ${CMAKE_BINARY_DIR}/theory_check.csv)
  set_tests_properties(bench:theory_check PROPERTIES LABELS "bench")
endif()

# KLU versus UMFPACK on optimal Netlib bases (docs/lp-engine.md, "Choice of the LU").
add_executable(duet_bench_lu_choice lu_choice.cpp)
target_link_libraries(duet_bench_lu_choice PRIVATE duet_milp SuiteSparse::klu SuiteSparse::umfpack)
duet_target_warnings(duet_bench_lu_choice)

# dRRT* against the fast two-disc planner (docs/benchmarks.md, "dRRT*").
add_executable(duet_bench_drrt drrt_bench.cpp)
target_link_libraries(duet_bench_drrt PRIVATE duet_planners duet_scene)
duet_target_warnings(duet_bench_drrt)

# Kuka geometry: IK over the reach annulus, collision-query throughput
# (docs/benchmarks.md, "Kuka geometry").
add_executable(duet_bench_kuka_geometry kuka_geometry_bench.cpp)
target_link_libraries(duet_bench_kuka_geometry PRIVATE duet_geometry)
duet_target_warnings(duet_bench_kuka_geometry)

# The Kuka MotionOracle on one problem: roadmap build and query times (docs/benchmarks.md, "Kuka oracle").
add_executable(duet_bench_kuka_oracle kuka_oracle_bench.cpp)
target_link_libraries(duet_bench_kuka_oracle PRIVATE duet_planners)
duet_target_warnings(duet_bench_kuka_oracle)

# Smoothing of TOM plans, picker and Kuka (docs/smoothing.md; paper Fig. 9).
add_executable(duet_bench_smoothing smoothing_bench.cpp)
target_link_libraries(duet_bench_smoothing PRIVATE duet_planners duet_scene duet_check)
duet_target_warnings(duet_bench_smoothing)

# The two-arm ratio diagnosis: one problem, one method, failures by cause, paired and
# one-arm transfers (docs/kuka.md, "The two-arm advantage").
add_executable(duet_bench_kuka_ratio kuka_ratio_bench.cpp)
target_link_libraries(duet_bench_kuka_ratio PRIVATE duet_planners duet_check duet_scene)
duet_target_warnings(duet_bench_kuka_ratio)

# Endpoint collisions of paired Kuka grasps in the shared rectangle, per link radius.
add_executable(duet_bench_kuka_pair_probe kuka_pair_probe.cpp)
target_link_libraries(duet_bench_kuka_pair_probe PRIVATE duet_geometry)
duet_target_warnings(duet_bench_kuka_pair_probe)

# The largest number of paired transfers a Kuka instance allows: simultaneous grasps at
# starts and goals, maximum matching (docs/kuka.md, "The two-arm advantage").
add_executable(duet_bench_kuka_pair_bound kuka_pair_bound.cpp)
target_link_libraries(duet_bench_kuka_pair_bound PRIVATE duet_planners duet_scene)
duet_target_warnings(duet_bench_kuka_pair_bound)

# TOM against the proven optimum / certified lower bound on picker instances
# (docs/benchmarks.md, "Exact optima and certified gaps").
add_executable(duet_bench_exact_gap exact_gap_bench.cpp)
target_link_libraries(duet_bench_exact_gap PRIVATE duet_facade)
duet_target_warnings(duet_bench_exact_gap)

# Paired transfers whose end states are free: does the planner find them
# (docs/kuka.md, "The two-arm advantage").
add_executable(duet_bench_kuka_pair_motions kuka_pair_motions.cpp)
target_link_libraries(duet_bench_kuka_pair_motions PRIVATE duet_planners duet_scene)
duet_target_warnings(duet_bench_kuka_pair_motions)

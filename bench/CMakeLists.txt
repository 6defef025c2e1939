# Benchmark programs (see docs/benchmarks.md). Peers (CLP, CBC, GLPK, HiGHS) are
# run as external processes by the scripts here, never linked.

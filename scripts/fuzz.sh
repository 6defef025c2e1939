#!/usr/bin/env bash
# Build the libFuzzer targets (fuzz/) in build-fuzz/ with clang and run each for a set
# time on a corpus seeded from ../shared/data and examples/ (docs/reliability.md).
#
#   scripts/fuzz.sh [SECONDS] [TARGET...]    default 60 s each, all five targets
#
# Findings (crash-*, timeout-*, oom-*, leak-*) land in build-fuzz/artifacts/TARGET/; each
# one fixed becomes a regression input under tests/fuzz/TARGET/. The corpus grows in
# build-fuzz/corpus/TARGET/ across runs; build-fuzz/fuzz-log.tsv records each run's time.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
seconds="${1:-60}"
shift || true
targets=("$@")
[ "${#targets[@]}" -gt 0 ] || targets=(fuzz_mps_fixed fuzz_mps_free fuzz_tsplib fuzz_problem fuzz_solution)
build="${DUET_FUZZ_BUILD:-$root/build-fuzz}"
# The shared data: DUET_DATA_DIR, else the main build's setting, else ../shared/data.
data="${DUET_DATA_DIR:-}"
if [ -z "$data" ] && [ -f "$root/build/CMakeCache.txt" ]; then
  data=$(sed -n 's/^DUET_DATA_DIR:PATH=//p' "$root/build/CMakeCache.txt")
fi
data="${data:-$root/../shared/data}"

if [ ! -f "$build/CMakeCache.txt" ]; then
  CC=clang CXX=clang++ cmake -S "$root" -B "$build" -DDUET_FUZZ=ON -DDUET_BUILD_TESTS=OFF \
    -DDUET_BUILD_BENCH=OFF -DDUET_PYTHON=OFF -DCMAKE_BUILD_TYPE=RelWithDebInfo >/dev/null
fi
cmake --build "$build" -j "${JOBS:-2}" --target "${targets[@]}"

# Seeds: small files only (libFuzzer mutates inputs up to -max_len bytes).
seed() {  # seed TARGET FILE...
  local dir="$build/corpus/$1"
  shift
  mkdir -p "$dir"
  local f
  for f in "$@"; do
    [ -f "$f" ] || continue
    [ "$(stat -c %s "$f")" -le 65536 ] || continue
    cp -n "$f" "$dir/$(basename "$f")" 2>/dev/null || true
  done
}

# User + system CPU seconds of the finished children of this shell (`times` must run in
# this shell, not in a command substitution's subshell).
cpu_seconds() {
  times >"$build/.times"
  tail -n 1 "$build/.times" | awk '{
    split($1, u, /[ms]/); split($2, s, /[ms]/); printf "%d\n", u[1] * 60 + u[2] + s[1] * 60 + s[2] }'
}

for t in "${targets[@]}"; do
  case "$t" in
    fuzz_mps_fixed | fuzz_mps_free) seed "$t" "$data"/netlib/*.mps "$data"/miplib/*.mps ;;
    fuzz_tsplib) seed "$t" "$data"/tsplib-tsp/* "$data"/tsplib-atsp/* ;;
    fuzz_problem)
      problems=()
      for f in "$root"/examples/*.json "$root"/tests/core/data/*.json; do
        case "$f" in *.solution.json) ;; *) problems+=("$f") ;; esac
      done
      seed "$t" "${problems[@]}"
      ;;
    fuzz_solution) seed "$t" "$root"/examples/*.solution.json ;;
    *) echo "fuzz.sh: unknown target $t" >&2; exit 2 ;;
  esac
  # Regression inputs are seeds too, so that a fixed finding stays covered.
  [ -d "$root/tests/fuzz/$t" ] && seed "$t" "$root/tests/fuzz/$t"/*
  mkdir -p "$build/artifacts/$t"
  start=$(date +%s)
  status=0
  # CPU seconds (user + system) of the run, as the shell's `times` reports for children.
  cpu_seconds >"$build/.cpu_before"
  cpu_before=$(cat "$build/.cpu_before")
  nice -n "${FUZZ_NICE:-19}" "$build/bin/$t" -max_total_time="$seconds" -timeout=5 -rss_limit_mb=2048 \
    -max_len=65536 -print_final_stats=1 -artifact_prefix="$build/artifacts/$t/" "$build/corpus/$t" \
    >"$build/$t.log" 2>&1 || status=$?
  cpu_seconds >"$build/.cpu_after"
  cpu=$(($(cat "$build/.cpu_after") - cpu_before))
  end=$(date +%s)
  # date, target, wall seconds, CPU seconds, exit status (0: no finding)
  printf '%s\t%s\t%s\t%s\t%s\n' "$(date -u +%FT%TZ)" "$t" "$((end - start))" "$cpu" "$status" \
    >>"$build/fuzz-log.tsv"
  echo "fuzz.sh: $t ran $((end - start)) s wall, $cpu s CPU, exit $status" \
    "($(ls "$build/artifacts/$t" | wc -l) artifacts)"
done

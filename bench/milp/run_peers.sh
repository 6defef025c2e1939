#!/usr/bin/env bash
# MIPLIB 3 peer benchmark: duet, CBC and HiGHS on the same files in one run.
#
#   bench/milp/run_peers.sh [--limit S] [--instances "p0033 egout ..."] [--out FILE.csv] [--duet PATH] [--jobs N]
#
# --jobs N splits the instances round-robin over N workers that run side by side
# (each worker runs duet, CBC and HiGHS on its instance one after the other, so at
# most N solver processes run at once; use N <= the number of cores) and writes
# one CSV with all rows.
# Defaults: 300 s per instance and solver, all instances of
# ../shared/data/miplib/optima.tsv, bench/milp/results/miplib-<date>.csv.
# Peers run as external processes only (never linked): CBC as
# `cbc FILE -threads 1 -sec S -solve` (Debian coinor-cbc), HiGHS through the npm
# package `highs` (installed here into bench/milp/node_modules on first use).
# Each row: version, host, date, limit_s, instance, solver, status, objective,
# bound, nodes, time_s (the solver's own wall-clock time of the solve: duet's
# time_s, CBC's "Wallclock seconds", HiGHS's run() time without the Wasm load),
# wall_s (the whole process as measured by this script), optimum.
# bench/milp/miplib_table.py turns the CSV into the docs/benchmarks.md table.
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
root="$(cd "$here/../.." && pwd)"
data="$root/../shared/data/miplib"
limit=300
instances=""
out=""
duet="$root/build/bin/duet"
jobs=1
while [ $# -gt 0 ]; do
  case "$1" in
    --limit) limit="$2"; shift 2 ;;
    --instances) instances="$2"; shift 2 ;;
    --out) out="$2"; shift 2 ;;
    --duet) duet="$2"; shift 2 ;;
    --jobs) jobs="$2"; shift 2 ;;
    *) echo "unknown argument $1" >&2; exit 2 ;;
  esac
done
[ -d "$data" ] || { echo "MIPLIB data not found at $data" >&2; exit 2; }
[ -x "$duet" ] || { echo "duet binary not found at $duet (build it first)" >&2; exit 2; }
command -v cbc >/dev/null || { echo "cbc not found (apt-get install coinor-cbc)" >&2; exit 2; }
if [ ! -d "$here/node_modules/highs" ]; then
  (cd "$here" && npm install --no-save --silent highs >/dev/null)
fi
[ -n "$instances" ] || instances="$(tail -n +2 "$data/optima.tsv" | cut -f1 | tr '\n' ' ')"
[ -n "$out" ] || { mkdir -p "$here/results"; out="$here/results/miplib-$(date -u +%Y%m%dT%H%M%S).csv"; }
case "$jobs" in ''|*[!0-9]*|0) echo "--jobs needs a positive integer, got '$jobs'" >&2; exit 2 ;; esac
if [ "$jobs" -gt 1 ]; then
  parts=()
  pids=()
  for k in $(seq 0 $((jobs - 1))); do
    mine="$(echo $instances | tr ' ' '\n' | awk -v k="$k" -v n="$jobs" 'NF && (NR - 1) % n == k' | tr '\n' ' ')"
    [ -n "$mine" ] || continue
    part="$out.part$k"
    parts+=("$part")
    "$0" --limit "$limit" --instances "$mine" --out "$part" --duet "$duet" --jobs 1 >/dev/null &
    pids+=("$!")
  done
  status=0
  for p in "${pids[@]}"; do wait "$p" || status=1; done
  [ "$status" -eq 0 ] || { echo "a worker failed; partial results in ${parts[*]}" >&2; exit 1; }
  head -1 "${parts[0]}" > "$out.tmp"
  for part in "${parts[@]}"; do tail -n +2 "$part" >> "$out.tmp"; done
  mv "$out.tmp" "$out"
  rm -f "${parts[@]}"
  echo "$out"
  exit 0
fi
version="$("$duet" --version 2>/dev/null | head -1 | tr ',' ' ')"
host="$(hostname)"
when="$(date -u +%Y-%m-%dT%H:%M:%SZ)"
echo "version,host,date,limit_s,instance,solver,status,objective,bound,nodes,time_s,wall_s,optimum" > "$out"
now() { date +%s.%N; }
field() { /usr/bin/python3 -c 'import json,sys; d=json.loads(sys.argv[1]); v=d.get(sys.argv[2]); print("" if v is None else v)' "$1" "$2"; }
for name in $instances; do
  file="$data/$name.mps"
  opt="$(awk -F'\t' -v n="$name" '$1==n {print $5}' "$data/optima.tsv")"
  row() { echo "$version,$host,$when,$limit,$name,$1,$2,$3,$4,$5,$6,$7,$opt" >> "$out"; }
  wall() { awk -v a="$t0" -v b="$t1" 'BEGIN {printf "%.3f", b - a}'; }
  # duet
  t0=$(now)
  j="$(timeout $((limit + 60)) "$duet" milp "$file" --time-limit "$limit" --json --quiet 2>/dev/null || true)"
  t1=$(now)
  if [ -n "$j" ]; then
    row duet "$(field "$j" status)" "$(field "$j" objective)" "$(field "$j" bound)" "$(field "$j" nodes)" "$(field "$j" time_s)" "$(wall)"
  else
    row duet crashed "" "" "" "$(wall)" "$(wall)"
  fi
  # CBC
  t0=$(now)
  log="$(timeout $((limit + 60)) cbc "$file" -threads 1 -sec "$limit" -solve 2>&1 || true)"
  t1=$(now)
  st=other
  echo "$log" | grep -q "Result - Optimal solution found" && st=optimal
  echo "$log" | grep -q "Result - Stopped on time" && st=time_limit
  echo "$log" | grep -q "Result - Problem proven infeasible" && st=infeasible
  obj="$(echo "$log" | awk '/^Objective value:/ {print $3; exit}')"
  bnd="$(echo "$log" | awk '/^Lower bound:/ {print $3; exit}')"
  nodes="$(echo "$log" | awk '/^Enumerated nodes:/ {print $3; exit}')"
  secs="$(echo "$log" | awk '/^Total time/ {print $NF; exit}')"
  [ -n "$secs" ] || secs="$(wall)"
  row cbc "$st" "$obj" "$bnd" "$nodes" "$secs" "$(wall)"
  # HiGHS
  t0=$(now)
  j="$(cd "$here" && timeout $((limit + 60)) node highs_solve.mjs "$file" "$limit" 2>/dev/null | tail -1 || true)"
  t1=$(now)
  if [ -n "$j" ]; then
    row highs "$(field "$j" status)" "$(field "$j" objective)" "$(field "$j" bound)" "$(field "$j" nodes)" "$(field "$j" time_s)" "$(wall)"
  else
    row highs crashed "" "" "" "$(wall)" "$(wall)"
  fi
  echo "$name done" >&2
done
echo "$out"

#!/usr/bin/env bash
# Per-instance status, objective and simplex-iteration counts of `duet lp` on the
# Netlib LPs and of `duet tsp` on the TSPLIB ATSP instances, as one CSV on stdout.
# The counts are deterministic; a refactoring of the simplex that does not change
# its arithmetic must reproduce them exactly (compare two CSVs with
#   diff <(cut -d, -f1-7 before.csv) <(cut -d, -f1-7 after.csv)
# the last column, wall time, is informational only).
#
# Usage: bench/lp_refactor_counts.sh [DUET_BINARY] [DATA_DIR] > counts.csv
#   DUET_BINARY  default build/bin/duet
#   DATA_DIR     default /work/shared/data (netlib/ and tsplib-atsp/ below it)
# Environment:
#   TIMEOUT_S    wall-clock cap per run (default 60); an instance that does not
#                finish in time is listed with status "skipped_timeout"
#   SKIP         space-separated instance names not to run at all (status "skipped")
#
# The TSP runs use --heuristic-time 0 (local search only, no timed kicks): the
# iterated local search stops on the clock, so with its default budget the start
# tour, and with it the branch-and-cut counts, may vary from run to run.
set -u
DUET=${1:-build/bin/duet}
DATA=${2:-/work/shared/data}
TIMEOUT_S=${TIMEOUT_S:-60}
SKIP=" ${SKIP:-} "

echo "set,instance,status,objective,iterations,nodes,lp_iterations,time_s"

csv_field() { jq -r "$1 // \"\"" <<<"$2"; }

for f in "$DATA"/netlib/*.mps; do
  name=$(basename "$f" .mps)
  if [[ "$SKIP" == *" $name "* ]]; then echo "netlib,$name,skipped,,,,,"; continue; fi
  out=$(timeout "$TIMEOUT_S" "$DUET" --quiet lp "$f" --json 2>/dev/null)
  rc=$?
  if [[ $rc -eq 124 ]]; then echo "netlib,$name,skipped_timeout,,,,,"; continue; fi
  if [[ -z "$out" ]]; then echo "netlib,$name,error_rc$rc,,,,,"; continue; fi
  echo "netlib,$name,$(csv_field .status "$out"),$(jq -r '.objective | if . == null then "" else tostring end' <<<"$out"),$(csv_field .iterations "$out"),,,$(csv_field .time_s "$out")"
done

for f in "$DATA"/tsplib-atsp/*.atsp; do
  name=$(basename "$f" .atsp)
  if [[ "$SKIP" == *" $name "* ]]; then echo "atsp,$name,skipped,,,,,"; continue; fi
  out=$(timeout "$TIMEOUT_S" "$DUET" --quiet tsp "$f" --json --heuristic-time 0 2>/dev/null)
  rc=$?
  if [[ $rc -eq 124 ]]; then echo "atsp,$name,skipped_timeout,,,,,"; continue; fi
  if [[ -z "$out" ]]; then echo "atsp,$name,error_rc$rc,,,,,"; continue; fi
  echo "atsp,$name,$(csv_field .status "$out"),$(jq -r '.length | if . == null then "" else tostring end' <<<"$out"),,$(csv_field .nodes "$out"),$(csv_field .lp_iterations "$out"),$(csv_field .time_s "$out")"
done

#!/usr/bin/env bash
# Search counts of the branch-and-cut on a fixed set of MIPLIB 3 files, as CSV:
# what must stay identical across a change that is meant to keep the search as
# it is (the search is deterministic: same model and options, same tree).
#
#   bench/milp/refactor_counts.sh [--bin build/bin/duet] [--timeout S] [--instances "p0033 ..."] [--out FILE.csv]
#
# One row per instance: instance, status, objective, bound, nodes, lp_iterations,
# cuts, time_s. Everything but time_s is compared. Each run is
# `duet milp FILE --json --time-limit 600`; an instance that runs longer than
# --timeout seconds (default 60) of wall clock is killed and its row has status
# "skipped". Default output: stdout.
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
root="$(cd "$here/../.." && pwd)"
data="${DUET_MIPLIB:-$root/../shared/data/miplib}"
[ -d "$data" ] || data=/work/shared/data/miplib
bin="$root/build/bin/duet"
timeout_s=60
out=""
instances="p0033 p0201 p0282 p0548 p2756 stein27 enigma flugpl lseu mod008 bell3a bell5 egout vpm1 vpm2 misc03 khb05250 gt2 rgn dcmulti fiber qnet1"
while [ $# -gt 0 ]; do
  case "$1" in
    --bin) bin="$2"; shift 2 ;;
    --timeout) timeout_s="$2"; shift 2 ;;
    --instances) instances="$2"; shift 2 ;;
    --out) out="$2"; shift 2 ;;
    -h|--help) sed -n 2,13p "$0"; exit 0 ;;
    *) echo "unknown option $1" >&2; exit 2 ;;
  esac
done
[ -x "$bin" ] || { echo "not an executable: $bin" >&2; exit 2; }
command -v jq >/dev/null || { echo "jq is required" >&2; exit 2; }
emit() { if [ -n "$out" ]; then echo "$1" >>"$out"; else echo "$1"; fi; }
[ -z "$out" ] || : >"$out"
emit "instance,status,objective,bound,nodes,lp_iterations,cuts,time_s"
for f in $instances; do
  file="$data/$f.mps"
  if [ ! -f "$file" ]; then
    emit "$f,missing,,,,,,"
    continue
  fi
  if json=$(timeout "$timeout_s" "$bin" milp "$file" --json --time-limit 600 2>/dev/null); then
    emit "$(jq -r '[$f, .status, (.objective // "" | tostring), (.bound // "" | tostring), .nodes, .lp_iterations, .cuts, .time_s] | map(tostring) | join(",")' --arg f "$f" <<<"$json")"
  else
    emit "$f,skipped,,,,,,"
  fi
done

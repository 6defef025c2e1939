#!/bin/sh
# TOM at scale, this build against a reference binary in the same run (docs/benchmarks.md,
# "TOM at scale: the sparse matching"). Instances: `duet generate picker -n N --seed 1
# --radius 0 --object-radius R` (R = 0.004 up to n = 2000, 0.002 above), straight-line
# planner, general space. Rows: n, which binary, method (tom = eager, lazy-tom), status,
# cost, tour_optimal, solve time_s, wall s, user s, max RSS KB (/usr/bin/time -v fields).
#   bench/tom_sparse_scale.sh BUILD_DIR REF_BINARY [OUT.csv]
# CASES (default "1000:tom 2000:lazy 4000:lazy 10000:lazy"); a case runs the reference
# too unless it is marked with a trailing "!" (e.g. "10000:lazy!"). Each process runs
# under a 4 GB address-space limit (ulimit -v) and --time-limit 120.
set -eu
build=${1:?usage: tom_sparse_scale.sh BUILD_DIR REF_BINARY [OUT.csv]}
ref=${2:?usage: tom_sparse_scale.sh BUILD_DIR REF_BINARY [OUT.csv]}
out=${3:-$(dirname "$0")/out/tom_sparse_scale.csv}
mkdir -p "$(dirname "$out")"
duet="$build/bin/duet"
tmp=$(mktemp -d)
echo "n,binary,method,status,cost,tour_optimal,time_s,wall_s,user_s,max_rss_kb" > "$out"
for case in ${CASES:-1000:tom 2000:lazy 4000:lazy 10000:lazy}; do
  n=${case%%:*}; rest=${case#*:}; mode=${rest%!}
  r=0.004; [ "$n" -gt 2000 ] && r=0.002
  p="$tmp/p$n.json"
  "$duet" --quiet generate picker -n "$n" --seed 1 --radius 0 --object-radius $r -o "$p"
  flag=""; [ "$mode" = lazy ] && flag="--lazy"
  bins="$duet"; [ "$rest" = "$mode" ] && bins="$duet $ref"
  for b in $bins; do
    name=this; [ "$b" = "$ref" ] && name=ref
    ( ulimit -v 4194304; /usr/bin/time -v "$b" --quiet solve "$p" --method tom $flag --planner straight \
        --time-limit 120 --json > "$tmp/o.json" 2> "$tmp/t.txt" ) || true
    python3 - "$tmp/o.json" "$tmp/t.txt" "$n" "$name" "$mode" >> "$out" <<'PY'
import json, re, sys
o, t, n, name, mode = sys.argv[1:]
try:
    d = json.load(open(o))
except Exception:
    d = {"status": "crashed"}
txt = open(t).read()
def f(key):
    m = re.search(re.escape(key) + r":\s*(\S+)", txt)
    return m.group(1) if m else ""
w = f("Elapsed (wall clock) time (h:mm:ss or m:ss)")
parts = [float(x) for x in w.split(":")] if w else []
wall = sum(x * 60 ** i for i, x in enumerate(reversed(parts))) if parts else ""
print(",".join(str(x) for x in [n, name, "tom" if mode == "tom" else "lazy-tom", d.get("status"), d.get("cost", ""),
      d.get("tour_optimal", ""), d.get("time_s", ""), wall, f("User time (seconds)"), f("Maximum resident set size (kbytes)")]))
PY
    tail -1 "$out"
  done
done
rm -rf "$tmp"

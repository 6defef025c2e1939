#!/usr/bin/env bash
# Reduced-cost fixing in the TSP branch-and-cut (docs/benchmarks.md, "Reduced-cost fixing
# of tour arcs"): `duet tsp --json` on TSPLIB instances with and without `--no-fixing`,
# and eager TOM at n = 1,000 (`--planner straight`) with this build against a reference
# binary built before the fixing, each case run in alternation.
#
#   bench/tsp_fixing.sh BUILD_DIR REF_DUET DATA_DIR OUT.csv
#
# Columns: case, variant, status, length, model_arcs, fixed_arcs, nodes, wall_s, user_s, max_rss_kb.
set -euo pipefail
build=$1 ref=$2 data=$3 out=$4
duet="$build/bin/duet"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
echo "case,variant,status,length,model_arcs,fixed_arcs,nodes,wall_s,user_s,max_rss_kb" > "$out"
row() {  # row CASE VARIANT JSON_FILE TIME_FILE
  python3 - "$@" >> "$out" <<'PY'
import json, sys
case, variant, jf, tf = sys.argv[1:5]
j = json.load(open(jf))
t = dict(l.strip().split("=", 1) for l in open(tf) if "=" in l)
length = j.get("length", j.get("cost"))
print(",".join(str(x) for x in [case, variant, j.get("status"), length, j.get("model_arcs", ""),
                                  j.get("fixed_arcs", ""), j.get("nodes", ""), t["wall"], t["user"], t["rss"]]))
PY
}
timed() {  # timed TIME_FILE JSON_FILE CMD...
  local tf=$1 jf=$2
  shift 2
  /usr/bin/time -f "wall=%e\nuser=%U\nrss=%M" -o "$tf" "$@" > "$jf"
}
for f in tsplib-atsp/ft70.atsp tsplib-atsp/kro124p.atsp tsplib-atsp/ftv170.atsp tsplib-atsp/rbg323.atsp \
         tsplib-atsp/rbg443.atsp tsplib-tsp/gr202.tsp tsplib-tsp/a280.tsp tsplib-tsp/lin318.tsp; do
  name=$(basename "$f")
  timed "$tmp/t" "$tmp/j" "$duet" --quiet tsp "$data/$f" --json
  row "$name" fixing "$tmp/j" "$tmp/t"
  timed "$tmp/t" "$tmp/j" "$duet" --quiet tsp "$data/$f" --json --no-fixing
  row "$name" no-fixing "$tmp/j" "$tmp/t"
done
"$duet" --quiet generate picker -n 1000 --seed 1 --radius 0 --object-radius 0.004 -o "$tmp/p.json"
for rep in 1 2; do
  for b in "$duet" "$ref"; do
    v=fixing; [ "$b" = "$ref" ] && v=reference
    timed "$tmp/t" "$tmp/j" "$b" --quiet solve "$tmp/p.json" --method tom --planner straight --time-limit 120 --json
    row "tom-n1000" "$v" "$tmp/j" "$tmp/t"
  done
done

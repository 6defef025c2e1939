#!/bin/sh
# Eager TOM on the n = 24, 3-obstacle picker instances (radius 0.02), seeds SEEDS, with
# each of the binaries BIN... in turn on each seed (interleaved), one CSV row per run:
#   bin,seed,planner,status,cost,wall_s,user_s,valid
# Usage: bench/planner_o24.sh OUT.csv PLANNER BIN...   (env SEEDS="1 2 ...", EXTRA="--threads 2")
# Whole-process wall and user time from /usr/bin/time; every plan is checked with the
# first binary's `duet check`.
set -eu
out=$1; planner=$2; shift 2
seeds=${SEEDS:-"1 2 3 4 5 6 7 8 9 10"}
tmp=$(mktemp -d)
echo "bin,seed,planner,status,cost,wall_s,user_s,valid" > "$out"
for s in $seeds; do
  "$1" generate picker --objects 24 --seed "$s" --obstacles 3 --radius 0.02 > "$tmp/p$s.json"
  for bin in "$@"; do
    rm -f "$tmp/sol.json"
    /usr/bin/time -f "%e %U" -o "$tmp/time" "$bin" solve "$tmp/p$s.json" --planner "$planner" \
      ${EXTRA:-} --json -o "$tmp/sol.json" > "$tmp/out.json" || true
    status=$(python3 -c "import json,sys; print(json.load(open(sys.argv[1])).get('status'))" "$tmp/out.json" || echo error)
    cost=$(python3 -c "import json,sys; c=json.load(open(sys.argv[1])).get('cost'); print('nan' if c is None else '%.6f' % c)" "$tmp/out.json")
    if "$1" check "$tmp/p$s.json" "$tmp/sol.json" > /dev/null 2>&1; then valid=1; else valid=0; fi
    # (time writes "Command exited with non-zero status" first when the solve fails)
    echo "$bin,$s,$planner,$status,$cost,$(tail -1 "$tmp/time" | cut -d' ' -f1),$(tail -1 "$tmp/time" | cut -d' ' -f2),$valid" >> "$out"
  done
done
rm -rf "$tmp"

#!/usr/bin/env bash
# Deterministic dRRT* counts (duet_bench_drrt --iterations): per query the costs,
# iteration counts, statuses and certificate flags, without the timing columns, for
# three fixed configurations (best-first share 1.0, 0.3 and 0.0, i.e. from the pure
# A*-like sweep to plain random dRRT* expansion). Two builds of the planner that search
# identically print identical files (compare with diff).
#
#   bench/drrt_counts.sh BUILD_DIR OUT.csv   (also writes OUT-kuka.csv)
set -euo pipefail
build=${1:?build dir}
out=${2:?output csv}
bench="$build/bin/duet_bench_drrt"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
echo "config,query,kind,fast_ok,fast_cost,drrt_ok,drrt_cost,iterations,converged,valid,shortest_paths_max,roadmap_lower_bound,drrt_status" >"$out"
for cfg in "bf1.0:2000:1.0" "bf0.3:1500:0.3" "bf0.0:1500:0.0"; do
  IFS=: read -r name iters bf <<<"$cfg"
  "$bench" --random 16 --corridors 8 --vertices 1000 --long-subset 0 --iterations "$iters" --best-first "$bf" \
    --csv "$tmp/$name.csv" >/dev/null
  # Drop the wall/CPU columns (5, 8, 9, 13) and the unused long-run columns (14, 15).
  tail -n +2 "$tmp/$name.csv" | awk -F, -v OFS=, -v c="$name" '{print c,$1,$2,$3,$4,$6,$7,$10,$11,$12,$16,$17,$18}' >>"$out"
done
# Kuka: every transfer and home transit of examples/kuka-4.json over lazily checked 7-D
# roadmaps (300 vertices per arm), with and without the straight motion first.
kuka="$build/bin/duet_bench_kuka_oracle"
src=$(cd "$(dirname "$0")/.." && pwd)
"$kuka" "$src/examples/kuka-4.json" --vertices 300 --iterations 400 --csv "${out%.csv}-kuka.csv" >/dev/null

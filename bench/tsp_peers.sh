#!/bin/sh
# duet tsp against CBC and HiGHS on the MTZ exports of the 19 TSPLIB ATSP
# instances (docs/benchmarks.md, "Peers on the MTZ exports"). One run each, LIMIT seconds (default 300).
# Writes bench/out/tsp_peers.tsv: name, optimum, duet status/length/time,
# cbc status/objective/time, highs status/objective/time.
# Usage: bench/tsp_peers.sh BUILD_DIR [LIMIT]   (HIGHS_JS: path of the npm `highs` package)
# INSTANCES="br17 ftv33 ..." runs only those; OUT=FILE.tsv writes there instead (two
# halves can run side by side, one per core, and be concatenated).
set -eu
build=${1:?usage: tsp_peers.sh BUILD_DIR [LIMIT]}
limit=${2:-300}
here=$(cd "$(dirname "$0")" && pwd)
data="$here/../../shared/data/tsplib-atsp"
out="$here/out"; mkdir -p "$out"
. "$here/peer_mip.sh"
tsv=${OUT:-"$out/tsp_peers.tsv"}
printf 'name\toptimum\tduet_status\tduet_length\tduet_s\tcbc_status\tcbc_obj\tcbc_s\thighs_status\thighs_obj\thighs_s\n' > "$tsv"
tail -n +2 "$data/optima.tsv" | while read -r name nodes opt; do
  if [ -n "${INSTANCES:-}" ]; then
    case " $INSTANCES " in *" $name "*) ;; *) continue ;; esac
  fi
  mps="$out/$name.mps"
  d=$("$build/bin/duet" --quiet tsp "$data/$name.atsp" --json --time-limit "$limit" --export-mps "$mps")
  dline=$(printf '%s' "$d" | python3 -c 'import json,sys; d=json.load(sys.stdin); print(d["status"], d["length"], "%.2f" % d["time_s"], sep="\t")')
  cline=$(peer_cbc "$mps" "$limit")
  hline=$(peer_highs "$mps" "$limit")
  printf '%s\t%s\t%s\t%s\t%s\n' "$name" "$opt" "$dline" "$cline" "$hline" | tee -a "$tsv"
done

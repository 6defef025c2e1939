#!/usr/bin/env bash
# The hand measurements of docs/reliability.md ("Hostile and huge inputs"): a 1 GB file
# of random bytes given to every reader, and an MPS file with 10^6 nonzeros read by
# `duet lp`. Wall time and peak resident set from /usr/bin/time. Needs about 1.1 GB of
# disk in a temporary directory (removed afterwards).
#
#   scripts/measure-hostile-inputs.sh [DUET_BINARY]    default build/bin/duet
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
duet="$(realpath "${1:-$root/build/bin/duet}")"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT

measure() {  # measure LABEL COMMAND...: "label: exit E, W s, R MB"
  local label="$1"
  shift
  local status=0
  /usr/bin/time -f "%e %M" -o "$tmp/time" "$@" >"$tmp/out" 2>"$tmp/err" || status=$?
  read -r wall rss < <(tail -n 1 "$tmp/time")
  printf '%-44s exit %d, %6.2f s, %6d MB  %s\n' "$label" "$status" "$wall" "$((rss / 1024))" \
    "$(head -c 110 "$tmp/err" | tr '\n' ' ')"
}

head -c 1000000000 /dev/urandom >"$tmp/garbage.bin"
measure "1 GB garbage: duet solve" "$duet" solve "$tmp/garbage.bin"
measure "1 GB garbage: duet check" "$duet" check "$root/examples/picker-6.json" "$tmp/garbage.bin"
measure "1 GB garbage: duet lp" "$duet" lp "$tmp/garbage.bin"
measure "1 GB garbage: duet tsp" "$duet" tsp "$tmp/garbage.bin"
rm -f "$tmp/garbage.bin"

# A sparse LP: 10^5 rows, 2 * 10^5 columns, 5 nonzeros per column (10^6 in all),
# free MPS, with bounds that keep it feasible and bounded.
python3 - "$tmp/big.mps" <<'PY'
import random, sys
rows, cols, per = 100000, 200000, 5
rng = random.Random(1)
with open(sys.argv[1], "w") as f:
    f.write("NAME big\nROWS\n N obj\n")
    for i in range(rows):
        f.write(f" L r{i}\n")
    f.write("COLUMNS\n")
    for j in range(cols):
        f.write(f" x{j} obj {-1 - rng.random():.6f}\n")
        for i in rng.sample(range(rows), per):
            f.write(f" x{j} r{i} {rng.random() + 0.1:.6f}\n")
    f.write("RHS\n")
    for i in range(rows):
        f.write(f" rhs r{i} 10\n")
    f.write("BOUNDS\n")
    for j in range(cols):
        f.write(f" UP bnd x{j} 1\n")
    f.write("ENDATA\n")
PY
echo "big.mps: $(stat -c %s "$tmp/big.mps") bytes"
measure "10^6 nonzeros: duet lp (read, 0.01 s solve)" "$duet" lp "$tmp/big.mps" --time-limit 0.01

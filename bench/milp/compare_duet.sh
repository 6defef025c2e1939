#!/usr/bin/env bash
# duet against duet on MIPLIB 3 files: two (or more) duet binaries, one after
# the other on each instance (so that both see the same machine load), one
# process at a time, niced.
#
#   bench/milp/compare_duet.sh --instances "bell5 mas76 ..." [--limit S] [--out FILE.tsv] BINARY...
#
# One TSV row per instance and binary: instance, binary name, status,
# objective, time_s (duet's own), nodes, gap, bound, user CPU seconds of the
# process. Defaults: 60 s, bench/out/compare-<date>.tsv.
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
root="$(cd "$here/../.." && pwd)"
data="$root/../shared/data/miplib"
limit=60
instances=""
out=""
bins=()
while [ $# -gt 0 ]; do
  case "$1" in
    --limit) limit="$2"; shift 2 ;;
    --instances) instances="$2"; shift 2 ;;
    --out) out="$2"; shift 2 ;;
    -h|--help) sed -n 2,10p "$0"; exit 0 ;;
    -*) echo "unknown option $1" >&2; exit 2 ;;
    *) bins+=("$1"); shift ;;
  esac
done
[ ${#bins[@]} -gt 0 ] || { echo "no duet binary given (see --help)" >&2; exit 2; }
[ -n "$instances" ] || { echo "--instances is required (see --help)" >&2; exit 2; }
[ -d "$data" ] || { echo "MIPLIB data not found at $data" >&2; exit 2; }
for b in "${bins[@]}"; do [ -x "$b" ] || { echo "not an executable: $b" >&2; exit 2; }; done
[ -n "$out" ] || { mkdir -p "$root/bench/out"; out="$root/bench/out/compare-$(date -u +%Y%m%dT%H%M%S).tsv"; }
tmp="$(mktemp)"
trap 'rm -f "$tmp"' EXIT
for f in $instances; do
  file="$data/$f.mps"
  [ -f "$file" ] || { echo "no file $file" >&2; exit 2; }
  for b in "${bins[@]}"; do
    json=$(/usr/bin/time -o "$tmp" -f "%U" nice -n 5 "$b" milp "$file" --time-limit "$limit" --json 2>/dev/null)
    row=$(echo "$json" | python3 -c 'import json,sys; d=json.load(sys.stdin); print(d["status"], d["objective"], round(d["time_s"], 2), d["nodes"], d["gap"], d["bound"], sep="\t")')
    printf '%s\t%s\t%s\t%s\n' "$f" "$(basename "$b")" "$row" "$(tail -1 "$tmp")" | tee -a "$out"
  done
done

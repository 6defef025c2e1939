#!/bin/sh
# Scale benchmark of the rearrangement methods (docs/benchmarks.md, "Rearrangement at scale").
#   bench/rearrangement_scale.sh tom  BUILD_DIR            TOM, whole `duet solve` command
#   bench/rearrangement_scale.sh milp BUILD_DIR [LIMIT]    MILP, then CBC and HiGHS on its export
# Instances: `duet generate picker -n N --seed S --radius 0` (n > 500 also with
# --object-radius 0.004: 1000 footprints of radius 0.01 do not fit on the unit table),
# straight-line planner, general space (the default), eager.
# tom:  NS (default "24 200 1000") x SEEDS (default "1 2 3"); wall and user CPU time of
#       the whole command (date +%s.%N around it; user CPU by /usr/bin/time), best of
#       REPEAT (default 3) runs; TSV bench/out/scale_tom.tsv.
# milp: NS (default "10 12") x SEEDS (default "1 2 3"), LIMIT seconds (default 300)
#       each for duet (--time-limit), CBC (`cbc F.mps -threads 1 -sec LIMIT -solve`) and
#       HiGHS (node bench/highs_mip.js F.mps LIMIT; HIGHS_JS: path of the npm `highs`
#       package) on the model duet exports (--export-mps: Eqs. A-I with MTZ subtour
#       rows); TSV bench/out/scale_milp.tsv. SKIP_PEERS=1 runs duet only, SKIP_DUET=1
#       the peers only, SKIP_CBC=1 HiGHS only (of the peers).
# OUT=FILE.tsv writes elsewhere. Run one at a time (nice -n 5 on a shared machine).
set -eu
mode=${1:?usage: rearrangement_scale.sh tom|milp BUILD_DIR [LIMIT]}
build=${2:?usage: rearrangement_scale.sh tom|milp BUILD_DIR [LIMIT]}
limit=${3:-300}
here=$(cd "$(dirname "$0")" && pwd)
out="$here/out"; mkdir -p "$out"
. "$here/peer_mip.sh"
duet="$build/bin/duet"
# The npm `highs` package as bench/lp_netlib.py installs it, unless HIGHS_JS says otherwise.
[ -n "${HIGHS_JS:-}" ] || [ ! -d "$HOME/.cache/duet-bench/node_modules/highs" ] ||
  export HIGHS_JS="$HOME/.cache/duet-bench/node_modules/highs"
[ -x "$duet" ] || { echo "no $duet (build the duet target first)" >&2; exit 2; }

generate() {  # n seed file
  extra=""
  [ "$1" -gt 500 ] && extra="--object-radius 0.004"
  # shellcheck disable=SC2086
  "$duet" --quiet generate picker -n "$1" --seed "$2" --radius 0 $extra -o "$3"
}
field() {  # json-text key...
  text=$1; shift
  printf '%s' "$text" | python3 -c 'import json,sys
d=json.load(sys.stdin)
print("\t".join(str(d.get(k, "-")) for k in sys.argv[1:]))' "$@"
}

case "$mode" in
tom)
  tsv=${OUT:-"$out/scale_tom.tsv"}
  printf 'n\tseed\tstatus\tcost\tqueries\ttour_optimal\ttour_method\tsolve_s\twall_s\tuser_s\n' > "$tsv"
  for n in ${NS:-24 200 1000}; do
    for s in ${SEEDS:-1 2 3}; do
      p="$out/scale-tom-$n-$s.json"
      generate "$n" "$s" "$p"
      # REPEAT runs (default 3); the row keeps the one with the least wall time.
      best=""
      for _ in $(seq "${REPEAT:-3}"); do
        t0=$(date +%s.%N)
        /usr/bin/time -f '%U' -o "$out/.time" "$duet" --quiet solve "$p" --method tom --planner straight --json \
          > "$out/.json" || true
        t1=$(date +%s.%N)
        wall=$(python3 -c "print('%.3f' % ($t1 - $t0))")
        if [ -z "$best" ] || python3 -c "import sys; sys.exit(0 if $wall < $best else 1)"; then
          best=$wall
          line=$(field "$(cat "$out/.json")" status cost planner_queries tour_optimal tour_method time_s)
          user=$(cat "$out/.time")
        fi
      done
      printf '%s\t%s\t%s\t%s\t%s\n' "$n" "$s" "$line" "$best" "$user" | tee -a "$tsv"
    done
  done
  ;;
milp)
  tsv=${OUT:-"$out/scale_milp.tsv"}
  printf 'n\tseed\tduet_status\tduet_cost\tduet_optimal\tduet_s\tcbc_status\tcbc_obj\tcbc_s\thighs_status\thighs_obj\thighs_s\n' > "$tsv"
  for n in ${NS:-10 12}; do
    for s in ${SEEDS:-1 2 3}; do
      p="$out/scale-milp-$n-$s.json"
      mps="$out/scale-milp-$n-$s.mps"
      generate "$n" "$s" "$p"
      if [ -n "${SKIP_DUET:-}" ]; then  # only export the model (the solve stops at once)
        "$duet" --quiet solve "$p" --method milp --planner straight --time-limit 0.001 --export-mps "$mps" > /dev/null || true
        dline=$(printf -- '-\t-\t-\t-')
      else
        j=$("$duet" --quiet solve "$p" --method milp --planner straight --time-limit "$limit" --export-mps "$mps" --json || true)
        dline=$(field "$j" status cost tour_optimal time_s)
      fi
      cline=$(printf -- '-\t-\t-'); hline=$cline
      if [ -z "${SKIP_PEERS:-}" ]; then
        [ -n "${SKIP_CBC:-}" ] || cline=$(peer_cbc "$mps" "$limit")
        hline=$(peer_highs "$mps" "$limit")
      fi
      printf '%s\t%s\t%s\t%b\t%s\n' "$n" "$s" "$dline" "$cline" "$hline" | tee -a "$tsv"
    done
  done
  ;;
*)
  echo "unknown mode '$mode' (expected tom or milp)" >&2; exit 2 ;;
esac

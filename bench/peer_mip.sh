# Shared by the peer benchmarks that run CBC and HiGHS on an MPS file duet exported
# (bench/tsp_peers.sh, bench/rearrangement_scale.sh). POSIX sh; source it after
# setting `here` to the bench/ directory.
#
#   peer_cbc MPS LIMIT     runs `cbc MPS -threads 1 -sec LIMIT -solve` (Debian coinor-cbc;
#                          killed at LIMIT + 60 s of wall time, since CBC's -sec counts CPU)
#                          and prints "status<TAB>objective<TAB>wall seconds": status is
#                          CBC's "Result - ..." line with blanks as underscores (none when
#                          it printed none), objective "-" when it reported none.
#   peer_highs MPS LIMIT   runs node bench/highs_mip.js (the npm `highs` package, HIGHS_JS
#                          to point elsewhere) and prints "status<TAB>objective<TAB>seconds"
#                          from its JSON (HiGHS's own solve time), or "error - -".
peer_cbc() {
  _t0=$(date +%s.%N)
  _log=$(timeout $(($2 + 60)) cbc "$1" -threads 1 -sec "$2" -solve 2>&1 || true)
  _t1=$(date +%s.%N)
  _status=$(printf '%s\n' "$_log" | grep -m1 '^Result - ' | sed 's/^Result - //; s/ /_/g')
  _obj=$(printf '%s\n' "$_log" | grep -m1 '^Objective value:' | awk '{print $3}')
  printf '%s\t%s\t%s\n' "${_status:-none}" "${_obj:--}" "$(python3 -c "print('%.2f' % ($_t1 - $_t0))")"
}

peer_highs() {
  _h=$(timeout $(($2 + 60)) node "$here/highs_mip.js" "$1" "$2" || true)
  printf '%s' "$_h" | python3 -c 'import json,sys
try:
    d=json.load(sys.stdin); print(d.get("status"), d.get("objective"), "%.2f" % d.get("time_s", 0), sep="\t")
except Exception:
    print("error\t-\t-")'
}

#!/usr/bin/env bash
# Runs bench theory_check and plots the ratio of synchronous two-arm transfer
# cost to single-arm transfer cost against n (paper Fig. 5), for random pairing
# and TOM's matching. Needs gnuplot (Debian gnuplot-nox).
#   bench/plot_theory.sh [BUILD_DIR] [OUT_DIR]
set -euo pipefail
build="${1:-build}"
out="${2:-docs}"
mkdir -p "$out"
"$build/bin/theory_check" --csv "$out/theory-check.csv" --verify
grep '^ratio_random_pairing,' "$out/theory-check.csv" | cut -d, -f2,3 | tr , ' ' > "$out/.random.dat"
grep '^ratio_tom_pairing,' "$out/theory-check.csv" | cut -d, -f2,3 | tr , ' ' > "$out/.tom.dat"
gnuplot <<GP
set terminal svg size 640,400 dynamic font "sans,12"
set output "$out/theory-check.svg"
set logscale x 2
set xlabel "objects n"
set ylabel "cost ratio: two arms / one arm"
set yrange [0.45:0.7]
set key top right
set grid
plot 0.636 title "estimate 0.636 (paper Eq. 15)" with lines lw 2 lc rgb "red", \
     0.5 title "lower limit 1/2" with lines dt 2 lc rgb "gray", \
     "$out/.random.dat" using 1:2 title "random pairing (measured)" with linespoints pt 7 lc rgb "blue", \
     "$out/.tom.dat" using 1:2 title "TOM pairing (min-weight matching)" with linespoints pt 5 lc rgb "dark-green"
GP
rm -f "$out/.random.dat" "$out/.tom.dat"
echo "wrote $out/theory-check.csv and $out/theory-check.svg"

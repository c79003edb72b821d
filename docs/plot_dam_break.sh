#!/usr/bin/env bash
# Plots the dam-break surge front that tests/test_dam_break.cpp measured (it writes
# dam_break_front_dfsph.csv and dam_break_front_iisph.csv into its working directory,
# build/tests) against Martin and Moyce (1952).
#   docs/plot_dam_break.sh [MEASURED_CSV] [OUT_PNG]
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
measured=${1:-build/tests/dam_break_front_dfsph.csv}
out=${2:-docs/dam_break_front.png}
experiment=tests/data/dam_break_surge_front.csv
gnuplot <<GP
set terminal pngcairo size 800,560 font "sans,11"
set output "$out"
set datafile separator ","
set title "Dam break surge front: hydrolink DFSPH vs Martin and Moyce (1952), n^2 = 2"
set xlabel "T = t sqrt(2 g / a)"
set ylabel "Z = z / a"
set xrange [0:3.5]
set yrange [0.8:4.5]
set grid
set key top left
plot "$experiment" every ::1 using 1:2 with points pt 7 ps 1.3 title "Martin and Moyce (1952)", \
     "$experiment" every ::1 using 1:(\$2*1.1) with lines dt 2 lc rgb "gray" title "experiment +10 %", \
     "$experiment" every ::1 using 1:(\$2*0.9) with lines dt 2 lc rgb "gray" title "experiment -10 %", \
     "$measured" every ::1 using 1:2 with lines lw 2 lc rgb "#1f77b4" title "hydrolink, r = a/25"
GP
echo "wrote $out"

#!/usr/bin/env bash
# Plots the learning curve of examples/optimize_gait.py (its evaluations.csv): every
# evaluation's body lengths per cycle and the best so far, into docs/optimize_gait.png.
#   docs/plot_gait.sh [EVALUATIONS_CSV]
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
measured=${1:-out/optimize_gait/evaluations.csv}
gnuplot <<GP
set terminal pngcairo size 900,480 font "sans,11"
set datafile separator ","
set output "docs/optimize_gait.png"
set title "CMA-ES over the amphibot's wave (amplitude, frequency, wave number), 2.5 s episodes"
set xlabel "evaluation"
set ylabel "body lengths per cycle"
set grid
set key left top
best = -1e9
keep(x) = (best = (x > best ? x : best), best)
plot "$measured" every ::1 using 2:7 with points pt 7 ps 0.8 title "each evaluation", \
     "$measured" every ::1 using 2:(keep(\$7)) with steps lw 2 title "best so far"
GP
echo "wrote docs/optimize_gait.png"

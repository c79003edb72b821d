#!/usr/bin/env bash
# Plots the viscous gravity current's front that tests/test_viscosity.cpp measured (it writes
# huppert_front.csv into its working directory, build/tests) against Huppert (1982) on log-log
# axes.
#   docs/plot_huppert.sh [MEASURED_CSV] [OUT_PNG]
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
measured=${1:-build/tests/huppert_front.csv}
out=${2:-docs/huppert_front.png}
gnuplot <<GP
set terminal pngcairo size 800,560 font "sans,11" noenhanced
set output "$out"
set datafile separator ","
set title "Viscous gravity current (20 ml, nu = 0.05 m^2/s, no-slip floor, r = 1 mm)"
set xlabel "t (s)"
set ylabel "front radius r_N (m)"
set logscale xy
set xrange [0.15:10]
set yrange [0.018:0.04]
set ytics (0.02, 0.025, 0.03, 0.035, 0.04)
set xtics (0.2, 0.5, 1, 2, 5, 10)
set grid
set key top left
plot "$measured" every ::1 using 1:3 with lines lw 2 lc rgb "gray" title "Huppert (1982): 0.894 (g V^3 t / 3 nu)^(1/8)", \
     "$measured" every ::1 using 1:2 with points pt 7 ps 0.8 lc rgb "#1f77b4" title "hydrolink"
GP
echo "wrote $out"

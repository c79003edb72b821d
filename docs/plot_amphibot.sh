#!/usr/bin/env bash
# Plots what tests/test_swimming.cpp measured (it writes amphibot_*_trajectory.csv and
# amphibot_*_joints.csv into its working directory, build/tests):
#   docs/amphibot_trajectories.png  top view of the head's path in the four runs
#   docs/amphibot_joints.png        joint angles and their targets in the forward run
#   docs/amphibot_speed.png         forward speed against amplitude (docs/amphibot_amplitude_sweep.csv,
#                                   measured by hand as docs/amphibot.md says) and the published band
#   docs/amphibot_beach.png         from ground to water (tests/test_beach.cpp, label long, writes
#                                   amphibot_beach_trajectory.csv): the head's path over the beach's
#                                   profile, its speed and the fluid force on it against time
#   docs/plot_amphibot.sh [MEASURED_DIR]
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
dir=${1:-build/tests}
gnuplot <<GP
set terminal pngcairo size 900,520 font "sans,11"
set datafile separator ","
set output "docs/amphibot_trajectories.png"
set title "amphibot head path, top view (pool walls at x = -0.8, 0.9 m and y = +-0.4 m)"
set xlabel "x (m)"
set ylabel "y (m)"
set size ratio -1
set xrange [-0.8:0.9]
set yrange [-0.4:0.4]
set grid
set key outside right top
plot "$dir/amphibot_forward_trajectory.csv" every ::1 using 2:3 with lines lw 2 title "forward (bias 0)", \
     "$dir/amphibot_turn_positive_trajectory.csv" every ::1 using 2:3 with lines lw 2 title "bias +0.1 rad", \
     "$dir/amphibot_turn_negative_trajectory.csv" every ::1 using 2:3 with lines lw 2 title "bias -0.1 rad", \
     "$dir/amphibot_reverse_trajectory.csv" every ::1 using 2:3 with lines lw 2 title "reversed wave", \
     "$dir/amphibot_forward_trajectory.csv" every ::1::1 using 2:3 with points pt 7 ps 1.2 lc rgb "black" title "starts", \
     "$dir/amphibot_turn_positive_trajectory.csv" every ::1::1 using 2:3 with points pt 7 ps 1.2 lc rgb "black" notitle, \
     "$dir/amphibot_turn_negative_trajectory.csv" every ::1::1 using 2:3 with points pt 7 ps 1.2 lc rgb "black" notitle, \
     "$dir/amphibot_reverse_trajectory.csv" every ::1::1 using 2:3 with points pt 7 ps 1.2 lc rgb "black" notitle
set output "docs/amphibot_joints.png"
set title "amphibot forward run: joint angles (solid) and travelling-wave targets (dashed)"
set size noratio
set xlabel "time (s)"
set ylabel "angle (rad)"
set autoscale
set key outside right top
set xrange [0:4]
plot for [j=0:6:3] "$dir/amphibot_forward_joints.csv" every 7::(j+1) using 1:3 with lines lw 2 lc j/3+1 title sprintf("joint %d", j + 1), \
     for [j=0:6:3] "$dir/amphibot_forward_joints.csv" every 7::(j+1) using 1:4 with lines dt 2 lw 1.5 lc j/3+1 notitle
set output "docs/amphibot_speed.png"
set title "amphibot forward speed at 1 Hz, one body wave, against anguilliform swimmers"
set size noratio
set xlabel "joint amplitude A (rad)"
set ylabel "body lengths per cycle"
set xrange [0.25:0.75]
set yrange [0:0.55]
set y2label "Strouhal number"
set y2range [0:1.5]
set y2tics
set key inside top left
set object 1 rect from 0.25,0.26 to 0.75,0.5 fc rgb "#d9ead3" fs solid 0.6 noborder behind
plot 0.26 with lines lc rgb "#6aa84f" dt 2 title "Kern and Koumoutsakos (2006): 0.26-0.5", \
     "docs/amphibot_amplitude_sweep.csv" every ::1 using 1:2 with linespoints lw 2 pt 7 title "hydrolink, r = 7.5 mm", \
     "docs/amphibot_amplitude_sweep.csv" every ::1 using 1:4 axes x1y2 with linespoints lw 1 pt 6 dt 3 title "Strouhal number (right axis)"
GP
if [[ -f $dir/amphibot_beach_trajectory.csv ]]; then
  gnuplot <<GP
set terminal pngcairo size 900,900 font "sans,11"
set datafile separator ","
set output "docs/amphibot_beach.png"
set multiplot layout 3,1
set grid
set key outside right top
set title "amphibot on models/beach: the head's path, top view (walls at y = +-0.6 m)"
set xlabel "x (m)"
set ylabel "y (m)"
set xrange [-1.3:1.2]
set yrange [-0.6:0.6]
set arrow 1 from -0.72,-0.6 to -0.72,0.6 nohead dt 2 lc rgb "#8b5a2b"
set arrow 2 from -0.54,-0.6 to -0.54,0.6 nohead dt 2 lc rgb "#1f77b4"
set arrow 3 from 0,-0.6 to 0,0.6 nohead dt 2 lc rgb "#8b5a2b"
set label 1 "crest" at -0.71,0.5
set label 2 "water line" at -0.53,0.5
set label 3 "toe" at 0.01,0.5
plot "$dir/amphibot_beach_trajectory.csv" every ::1 using 2:3 with lines lw 2 title "head"
unset arrow; unset label
set title "side view: the head's centre of mass over the beach's profile"
set ylabel "z (m)"
set yrange [-0.01:0.15]
plot (x < -0.72 ? 0.12 : (x < 0 ? -x/6 : 0)) with filledcurves y1=-0.01 lc rgb "#d2b48c" title "ground", \
     0.09 with lines dt 2 lc rgb "#1f77b4" title "still water", \
     "$dir/amphibot_beach_trajectory.csv" every ::1 using 2:4 with lines lw 2 lc rgb "black" title "head"
set title "head speed over the cycle centred on t, and the fluid force on the head"
set xlabel "time (s)"
set ylabel "speed (m/s)"
set y2label "force (N)"
set y2tics
set autoscale x
set yrange [0:*]
set y2range [*:*]
plot "$dir/amphibot_beach_trajectory.csv" every ::1 using 1:8 with lines lw 2 title "speed", \
     "$dir/amphibot_beach_trajectory.csv" every ::1 using 1:5 axes x1y2 with lines lw 1 title "force x", \
     "$dir/amphibot_beach_trajectory.csv" every ::1 using 1:7 axes x1y2 with lines lw 1 title "force z"
unset multiplot
GP
  echo "wrote docs/amphibot_beach.png"
fi
echo "wrote docs/amphibot_trajectories.png docs/amphibot_joints.png docs/amphibot_speed.png"

#!/usr/bin/env bash
# Cost per fluid particle-step against the number of particles: the benchmark dam break at
# r = 25, 12.5 and 6.25 mm (6 859, 59 319 and 474 552 fluid particles), each for the same
# simulated time, then bench/scaling.png. Run on an otherwise idle machine.
#
#   bench/scaling.sh [SECONDS [THREADS]]     (defaults: 0.2 s simulated, 2 threads)
#
# Writes bench/scaling.dat (particles, boundary particles, steps, ns per particle-step, bytes
# per fluid particle, the peak resident memory over the fluid particles: libraries included)
# and bench/scaling.png.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
seconds=${1:-0.2}
threads=${2:-2}
out=bench/scaling.dat
echo "# fluid_particles boundary_particles steps ns_per_particle_step bytes_per_fluid_particle" > "$out"
for world in bench/worlds/dam_break_7k.sdf bench/worlds/dam_break_59k.sdf bench/worlds/dam_break_470k.sdf; do
  report=$(OMP_NUM_THREADS=$threads build/bench/bench_dam_break "$world" "$seconds")
  echo "$report" | grep -E "^(fluid|boundary) particles|^steps|particle-steps per second|peak memory" >&2
  echo "$report" | awk '
    /^fluid particles/    { n = $3 }
    /^boundary particles/ { b = $3 }
    /^steps /             { s = $2 }
    /^particle-steps per second/ { rate = $4 }
    /^peak memory/        { bytes = $5 }
    END { printf "%d %d %d %.1f %d\n", n, b, s, 1000 / rate, bytes }' >> "$out"
done
cat "$out"
gnuplot <<GP
set terminal pngcairo size 800,500 font ",11"
set output "bench/scaling.png"
set logscale x
set xlabel "fluid particles"
set ylabel "wall time per fluid particle-step (ns, $threads threads)"
set yrange [0:*]
set key off
set grid
plot "$out" using 1:4 with linespoints lw 2 pt 7
GP
echo "wrote bench/scaling.png" >&2

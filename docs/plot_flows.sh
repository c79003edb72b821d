#!/usr/bin/env bash
# Pictures of the emitter worlds: runs worlds/printing.sdf and worlds/honey_pour.sdf at their
# defaults and plots their particles with gnuplot (python3 reads the binary VTK frames).
#   docs/plot_flows.sh [HYDROLINK]
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
hydrolink=${1:-build/hydrolink}
work=$(mktemp -d "${TMPDIR:-/tmp}/hydrolink-flows.XXXXXX")
trap 'rm -rf "$work"' EXIT

# frame FILE: "x y z" per particle of a fluid frame.
frame() {
  python3 - "$1" <<'PY'
import struct, sys
b = open(sys.argv[1], "rb").read()
i = b.index(b"POINTS "); j = b.index(b"\n", i); n = int(b[i:j].split()[1])
for k in range(n):
    print("%g %g %g" % struct.unpack(">3f", b[j + 1 + 12 * k:j + 13 + 12 * k]))
PY
}

"$hydrolink" run worlds/printing.sdf --out "$work/printing" --quiet
"$hydrolink" run worlds/honey_pour.sdf --out "$work/honey" --quiet
frame "$work/printing/fluid/fluid_000025.vtk" >"$work/p25.txt"
frame "$work/printing/fluid/fluid_000050.vtk" >"$work/p50.txt"
for f in 10 25 50; do frame "$work/honey/fluid/fluid_0000$f.vtk" >"$work/h$f.txt"; done

gnuplot <<GP
set terminal pngcairo size 1200,520 font "sans,11" noenhanced
set output "docs/printing.png"
set multiplot layout 1,2 title "worlds/printing.sdf: a bead of paste (nu = 20 m^2/s) from a nozzle on a gantry, seen from above"
set size ratio -1
set xlabel "x (m)"; set ylabel "y (m)"; set cblabel "z (m)"
set xrange [-0.03:0.03]; set yrange [-0.03:0.03]; set cbrange [0:0.003]
set title "t = 2.5 s: the x leg done"
plot "$work/p25.txt" using 1:2:3 with points pt 7 ps 0.5 palette notitle
set title "t = 5 s: after the corner, the y leg"
plot "$work/p50.txt" using 1:2:3 with points pt 7 ps 0.5 palette notitle
unset multiplot
set terminal pngcairo size 1200,440 font "sans,11" noenhanced
set output "docs/honey_pour.png"
set multiplot layout 1,3 title "worlds/honey_pour.sdf: cold honey (nu = 0.05 m^2/s) poured on a plate, side view (particles with |y| < 2 mm)"
set xlabel "x (m)"; set ylabel "z (m)"
set xrange [-0.04:0.04]; set yrange [0:0.065]
set title "t = 0.4 s"
plot "$work/h10.txt" using 1:(abs(\$2) < 0.002 ? \$3 : 1/0) with points pt 7 ps 0.5 notitle
set title "t = 1 s"
plot "$work/h25.txt" using 1:(abs(\$2) < 0.002 ? \$3 : 1/0) with points pt 7 ps 0.5 notitle
set title "t = 2 s"
plot "$work/h50.txt" using 1:(abs(\$2) < 0.002 ? \$3 : 1/0) with points pt 7 ps 0.5 notitle
unset multiplot
GP
echo "wrote docs/printing.png docs/honey_pour.png"

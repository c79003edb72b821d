#!/usr/bin/env bash
# The amphibot's forward swimming against the particle radius: worlds/amphibot_forward.sdf with
# only <particle_radius> changed, run to 4 s; prints, per radius, the fluid particles, the speed
# in body lengths per cycle (the head's centre of mass from 1 s, the end of the controller's
# start-up, to 4 s, along +x, the robot's initial heading), the tail's peak-to-peak sideways
# excursion (mean over the three cycles, from the line between its positions at each cycle's
# start and end, as tests/test_swimming.cpp measures it), the Strouhal number f A / U, the
# head's mean height, and the wall time.
#   docs/measure_amphibot_resolution.sh [HYDROLINK] [RADII in mm, default "9 7.5 6 5"]
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
hydrolink=${1:-build/hydrolink}
radii=${2:-9 7.5 6 5}
out=$(mktemp -d "${TMPDIR:-/tmp}/hydrolink-amphibot.XXXXXX")
trap 'rm -rf "$out"' EXIT
echo "r (mm), fluid particles, body lengths per cycle, tail peak to peak (m), Strouhal, head z (mm), wall (s)"
for r in $radii; do
  dir="$out/r$r"
  mkdir -p "$dir"
  python3 - "$r" "$PWD" >"$dir/world.sdf" <<'PY'
import re, sys
r, root = float(sys.argv[1]), sys.argv[2]
text = open("worlds/amphibot_forward.sdf").read()
text = text.replace("../models/", root + "/models/")
text = re.sub(r"<particle_radius>[^<]*", f"<particle_radius>{r / 1000:.6g}", text)
text = re.sub(r"<end_time>[^<]*", "<end_time>4", text)
text = re.sub(r"<rate>[^<]*", "<rate>50", text)
print(text, end="")
PY
  start=$(date +%s)
  "$hydrolink" run "$dir/world.sdf" --out "$dir/run" --quiet
  wall=$(( $(date +%s) - start ))
  python3 - "$dir/run" "$r" "$wall" <<'PY'
import csv, json, sys
run, r, wall = sys.argv[1], sys.argv[2], sys.argv[3]
body_length, period, steady, cycles = 0.552, 1.0, 1.0, 3  # docs/amphibot.md; the world's gait
head, tail = {}, {}
last = None
for row in csv.DictReader(open(f"{run}/bodies.csv")):
    t = round(float(row["time"]), 3)
    if row["link"] == "head":
        head[t] = (float(row["x"]), float(row["y"]), float(row["z"]))
    last = row["link"]
for row in csv.DictReader(open(f"{run}/bodies.csv")):
    if row["link"] == last:
        tail[round(float(row["time"]), 3)] = (float(row["x"]), float(row["y"]))
end = steady + cycles * period
speed = (head[end][0] - head[steady][0]) / body_length / cycles
excursion = 0.0
for c in range(cycles):
    a, b = steady + c * period, steady + (c + 1) * period
    offs = [tail[t][1] - (tail[a][1] + (tail[b][1] - tail[a][1]) * (t - a) / period)
            for t in tail if a - 1e-9 <= t <= b + 1e-9]
    excursion += (max(offs) - min(offs)) / cycles
u = speed * body_length / period
z = [head[t][2] for t in head if steady <= t <= end]
particles = json.load(open(f"{run}/summary.json")).get("fluid_particles", "?")
print(f"{r}, {particles}, {speed:.3f}, {excursion:.4f}, {excursion / period / u:.2f}, "
      f"{1000 * sum(z) / len(z):.1f}, {wall}")
PY
done

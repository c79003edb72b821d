#!/usr/bin/env bash
# The Martin & Moyce dam break (tests/worlds/martin_moyce.sdf) with free-slip and no-slip walls,
# at r = a/25 and a/50: prints the surge front's error against the experiment
# (tests/data/dam_break_surge_front.csv) at each measured T <= 3, for each wall setting.
#   docs/measure_dam_break_walls.sh [HYDROLINK] [RESOLUTIONS, default "25 50"]
# The front is the test's: the largest x of any particle plus its radius, over a, read from
# frames at 1 kHz (the frame times shorten a few steps, so a/25 differs slightly from the test).
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
hydrolink=${1:-build/hydrolink}
resolutions=${2:-25 50}
out=$(mktemp -d "${TMPDIR:-/tmp}/hydrolink-walls.XXXXXX")
trap 'rm -rf "$out"' EXIT
# name: plugin elements, fluid elements
variants=(
  "free-slip (plain walls, the default)||"
  "no-slip (no_slip walls)|<wall_friction>no_slip</wall_friction>|"
  "no-slip, boundary viscosity 1e-4|<wall_friction>no_slip</wall_friction>|<boundary_viscosity>1e-4</boundary_viscosity>"
)
for n in $resolutions; do
  for v in "${variants[@]}"; do
    IFS='|' read -r name plugin fluid <<<"$v"
    dir="$out/a$n-${#plugin}-${#fluid}"
    mkdir -p "$dir"
    python3 - "$n" "$plugin" "$fluid" >"$dir/world.sdf" <<'PY'
import re, sys
n, plugin, fluid = int(sys.argv[1]), sys.argv[2], sys.argv[3]
a = 0.05715
text = open("tests/worlds/martin_moyce.sdf").read()
text = re.sub(r"<particle_radius>[^<]*", f"<particle_radius>{a / n:.6g}", text)
text = re.sub(r"<end_time>[^<]*", f"<end_time>{3.2 / (2 * 9.81 / a) ** 0.5:.4f}", text)
text = re.sub(r"<rate>[^<]*", "<rate>1000", text)
text = text.replace("<solver>dfsph</solver>", "<solver>dfsph</solver>" + plugin)
text = text.replace("<viscosity>1e-6</viscosity>", "<viscosity>1e-6</viscosity>" + fluid)
print(text, end="")
PY
    start=$(date +%s)
    "$hydrolink" run "$dir/world.sdf" --out "$dir/run" --quiet
    echo "a/$n, $name: $(( $(date +%s) - start )) s"
    python3 - "$dir/run" "$n" <<'PY'
import csv, struct, sys
run, n = sys.argv[1], int(sys.argv[2])
a, g = 0.05715, 9.81
r = a / n
def front(f):
    b = open(f, "rb").read()
    i = b.index(b"POINTS "); j = b.index(b"\n", i); count = int(b[i:j].split()[1])
    return max(struct.unpack_from(">f", b, j + 1 + 12 * k)[0] for k in range(count))
curve = [(float(row["time"]) * (2 * g / a) ** 0.5, (front(run + "/" + row["file"]) + r) / a)
         for row in csv.DictReader(open(run + "/frames.csv"))]
def at(T):
    for (t0, z0), (t1, z1) in zip(curve, curve[1:]):
        if t1 >= T: return z0 + (T - t0) / (t1 - t0) * (z1 - z0)
    return curve[-1][1]
rows = [l.split(",") for l in open("tests/data/dam_break_surge_front.csv")
        if l[0].isdigit()]
print("  " + "  ".join(f"T = {float(T):.2f}: {100 * (at(float(T)) / float(Z) - 1):+.1f} %"
                       for T, Z in rows if float(T) <= 3))
PY
  done
done

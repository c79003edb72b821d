#!/usr/bin/env bash
# Runs a gait that examples/optimize_gait.py found (its best.txt) with the command line, in
# worlds/amphibot_forward.sdf with the world's own TravellingWave controller (start 0.2 s, ramp
# 0.8 s), and measures its speed as tests/test_swimming.cpp does: the head's displacement
# along the initial heading (+x) over the 3 cycles after the ramp, over the body length
# (0.552 m, nose to tail) and the cycles.
#   examples/gait_in_cli.sh [BEST_TXT] [OUT_DIR]
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
best=${1:-out/optimize_gait/best.txt}
out=${2:-out/gait_in_cli}
value() { awk -v k="$1" '$1 == k { print $2 }' "$best"; }
amplitude=$(value amplitude) frequency=$(value frequency) wave_number=$(value wave_number)
mkdir -p "$out"
sed -e "s|<amplitude>[^<]*</amplitude>|<amplitude>$amplitude</amplitude>|" \
    -e "s|<frequency>[^<]*</frequency>|<frequency>$frequency</frequency>|" \
    -e "s|<wave_number>[^<]*</wave_number>|<wave_number>$wave_number</wave_number>|" \
    -e "s|<rate>20</rate>|<rate>100</rate>|" \
    -e "s|<uri>\.\./models/|<uri>$PWD/models/|" worlds/amphibot_forward.sdf > "$out/world.sdf"
end=$(/usr/bin/python3 -c "print(round(1.0 + 3 / $frequency, 6))")
build/hydrolink run "$out/world.sdf" --until "$end" --out "$out/run" --quiet
/usr/bin/python3 - "$out/run/bodies.csv" "$frequency" "$end" <<'PY'
import csv, sys
rows = [r for r in csv.DictReader(open(sys.argv[1])) if r["link"] == "head"]
frequency, end = float(sys.argv[2]), float(sys.argv[3])
def x_at(t):
    return min(rows, key=lambda r: abs(float(r["time"]) - t))
a, b = x_at(1.0), x_at(end)
print(f"head x from {float(a['x']):.4f} m at {float(a['time']):.2f} s to {float(b['x']):.4f} m "
      f"at {float(b['time']):.2f} s: {(float(b['x']) - float(a['x'])) / 0.552 / 3:.4f} body "
      f"lengths per cycle at {frequency} Hz")
PY

#!/usr/bin/env bash
# Runs worlds/pour_cup.sdf at its defaults and prints what the issue asks of it: the share of the
# water in the target cup (inside its 4.5 cm inner radius, above its 12 mm floor) at each second,
# and the water's wrench on the hand: force, and torque about the wrist axis (x, through the
# hand frame's origin), every 0.2 s from bodies.csv.
#   docs/measure_pour.sh [HYDROLINK]
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
hydrolink=${1:-build/hydrolink}
out=$(mktemp -d "${TMPDIR:-/tmp}/hydrolink-pour.XXXXXX")
trap 'rm -rf "$out"' EXIT
"$hydrolink" run worlds/pour_cup.sdf --out "$out" --quiet
python3 - "$out" <<'PY'
import csv, math, struct, sys
out = sys.argv[1]
def points(f):
    b = open(f, "rb").read()
    i = b.index(b"POINTS "); j = b.index(b"\n", i); n = int(b[i:j].split()[1])
    return [struct.unpack(">3f", b[j + 1 + 12 * k:j + 13 + 12 * k]) for k in range(n)]
water = None  # particles at the start; the sink under the table takes what splashes off
for row in csv.DictReader(open(out + "/frames.csv")):
    t = float(row["time"])
    if abs(t - round(t)) > 1e-6: continue
    p = points(out + "/" + row["file"])
    water = water or len(p)
    inside = sum(1 for x, y, z in p if math.hypot(x, y - 0.075) < 0.045 and 0.012 < z < 0.07)
    print(f"t = {t:.0f} s: {inside} of {water} particles in the target cup "
          f"({100 * inside / water:.1f} %), {row['removed']} taken by the sink")
def rotate(q, v):  # q = (w, x, y, z)
    w, x, y, z = q
    u = (x, y, z)
    c = (u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0])
    c2 = (u[1] * c[2] - u[2] * c[1], u[2] * c[0] - u[0] * c[2], u[0] * c[1] - u[1] * c[0])
    return tuple(v[k] + 2 * (w * c[k] + c2[k]) for k in range(3))
print("time  force on the hand (N)          torque about the wrist axis (N m)")
for r in csv.DictReader(open(out + "/bodies.csv")):
    if r["link"] != "hand": continue
    t = float(r["time"])
    if abs(t * 5 - round(t * 5)) > 1e-6: continue
    q = tuple(float(r[k]) for k in ("qw", "qx", "qy", "qz"))
    com = [float(r[k]) for k in "xyz"]
    f = [float(r[k]) for k in ("fx", "fy", "fz")]
    tau = [float(r[k]) for k in ("tx", "ty", "tz")]
    # The wrist is the hand frame's origin: the centre of mass sits at (0, -0.042, -0.04) in it.
    d = rotate(q, (0.0, -0.042, -0.04))  # from the wrist to the centre of mass
    tau_x = tau[0] + d[1] * f[2] - d[2] * f[1]
    print(f"{t:4.1f}  ({f[0]:6.3f}, {f[1]:6.3f}, {f[2]:6.3f})   {tau_x:7.4f}")
PY

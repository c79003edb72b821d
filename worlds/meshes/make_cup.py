"""Writes a closed, outward-facing triangle mesh (OBJ) of a cup: a flat-bottomed cylinder with
walls and a floor of given thickness, the profile revolved about z in `n` segments.
  make_cup.py OUT.obj INNER_RADIUS HEIGHT WALL [N]"""
import math, sys

out, ri, h, w = sys.argv[1], *map(float, sys.argv[2:5])
n = int(sys.argv[5]) if len(sys.argv) > 5 else 48
ro = ri + w
# Cross-section in (r, z), counter-clockwise; points on the axis become single vertices.
profile = [(0.0, 0.0), (ro, 0.0), (ro, h), (ri, h), (ri, w), (0.0, w)]
verts, index = [], {}

def vertex(k, j):
    r, z = profile[k]
    key = (k, 0 if r == 0.0 else j % n)
    if key not in index:
        a = 2 * math.pi * key[1] / n
        index[key] = len(verts) + 1
        verts.append((r * math.cos(a), r * math.sin(a), z))
    return index[key]

tris = []
for k in range(len(profile)):
    k2 = (k + 1) % len(profile)
    for j in range(n):
        a0, a1, b0, b1 = vertex(k, j), vertex(k, j + 1), vertex(k2, j), vertex(k2, j + 1)
        for t in ((a0, a1, b1), (a0, b1, b0)):
            if len(set(t)) == 3:
                tris.append(t)

def volume():
    v = 0.0
    for t in tris:
        p = [verts[i - 1] for i in t]
        v += (p[0][0] * (p[1][1] * p[2][2] - p[1][2] * p[2][1]) -
              p[0][1] * (p[1][0] * p[2][2] - p[1][2] * p[2][0]) +
              p[0][2] * (p[1][0] * p[2][1] - p[1][1] * p[2][0])) / 6
    return v

if volume() < 0:
    tris = [(a, c, b) for a, b, c in tris]
with open(out, "w") as f:
    f.write(f"# cup: inner radius {ri} m, height {h} m, wall {w} m, {n} segments "
            f"(worlds/meshes/make_cup.py)\n")
    for v in verts:
        f.write("v %.6f %.6f %.6f\n" % v)
    for t in tris:
        f.write("f %d %d %d\n" % t)
print(f"{out}: {len(verts)} vertices, {len(tris)} triangles, volume {volume():.6g} m^3")

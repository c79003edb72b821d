#!/usr/bin/env python3
"""Writes the mesh files test_mesh.cpp reads (run from anywhere; the files are committed).

cube.stl, cube_binary.stl, cube.obj: the unit cube centred on the origin, 12 triangles,
counter-clockwise seen from outside. l_prism.dae: an L-shaped prism (volume 3) with a concave
edge. open_box.stl: the cube without its top face. flipped_top.stl: the cube with its top face
turned inward. not_a_mesh.stl: text that is no STL.
"""
import os
import struct

HERE = os.path.dirname(os.path.abspath(__file__))

CUBE_VERTICES = [(x, y, z) for x in (-0.5, 0.5) for y in (-0.5, 0.5) for z in (-0.5, 0.5)]
# Index = 4 x + 2 y + z with 0 for -0.5 and 1 for +0.5; two triangles per face, outward.
CUBE_FACES = {
    (-1, 0, 0): [(0, 1, 3), (0, 3, 2)],
    (1, 0, 0): [(4, 6, 7), (4, 7, 5)],
    (0, -1, 0): [(0, 4, 5), (0, 5, 1)],
    (0, 1, 0): [(2, 3, 7), (2, 7, 6)],
    (0, 0, -1): [(0, 2, 6), (0, 6, 4)],
    (0, 0, 1): [(1, 5, 7), (1, 7, 3)],
}


def cube_facets(top="outward"):
    for normal, triangles in CUBE_FACES.items():
        if normal == (0, 0, 1) and top == "missing":
            continue
        for t in triangles:
            if normal == (0, 0, 1) and top == "inward":
                t = t[::-1]
            yield normal, [CUBE_VERTICES[i] for i in t]


def write_ascii_stl(name, facets):
    lines = ["solid cube"]
    for normal, corners in facets:
        lines.append("  facet normal %g %g %g" % normal)
        lines.append("    outer loop")
        lines += ["      vertex %g %g %g" % c for c in corners]
        lines.append("    endloop")
        lines.append("  endfacet")
    lines.append("endsolid cube")
    with open(os.path.join(HERE, name), "w") as f:
        f.write("\n".join(lines) + "\n")


def write_binary_stl(name, facets):
    facets = list(facets)
    data = b"binary unit cube".ljust(80, b" ") + struct.pack("<I", len(facets))
    for normal, corners in facets:
        data += struct.pack("<12fH", *normal, *[x for c in corners for x in c], 0)
    with open(os.path.join(HERE, name), "wb") as f:
        f.write(data)


def write_obj(name):
    normals = list(CUBE_FACES)
    lines = ["# unit cube with per-face vertex normals"]
    lines += ["v %g %g %g" % v for v in CUBE_VERTICES]
    lines += ["vn %g %g %g" % n for n in normals]
    for k, n in enumerate(normals):
        for t in CUBE_FACES[n]:
            lines.append("f " + " ".join("%d//%d" % (i + 1, k + 1) for i in t))
    with open(os.path.join(HERE, name), "w") as f:
        f.write("\n".join(lines) + "\n")


def l_prism():
    """L outline (counter-clockwise from +z) extruded over z in [0, 1]."""
    outline = [(0, 0), (2, 0), (2, 1), (1, 1), (1, 2), (0, 2)]
    n = len(outline)
    vertices = [(x, y, 0) for x, y in outline] + [(x, y, 1) for x, y in outline]
    cap = [(3, 4, 5), (3, 5, 0), (3, 0, 1), (3, 1, 2)]  # fan from the reflex corner
    triangles = [(a + n, b + n, c + n) for a, b, c in cap] + [(a, c, b) for a, b, c in cap]
    for i in range(n):
        j = (i + 1) % n
        triangles += [(i, j, j + n), (i, j + n, i + n)]
    return vertices, triangles


def write_dae(name):
    vertices, triangles = l_prism()
    positions = " ".join("%g %g %g" % v for v in vertices)
    indices = " ".join("%d %d %d" % t for t in triangles)
    text = f"""<?xml version="1.0" encoding="utf-8"?>
<COLLADA xmlns="http://www.collada.org/2005/11/COLLADASchema" version="1.4.1">
  <asset>
    <unit name="meter" meter="1"/>
    <up_axis>Z_UP</up_axis>
  </asset>
  <library_geometries>
    <geometry id="l_prism" name="l_prism">
      <mesh>
        <source id="l_prism-positions">
          <float_array id="l_prism-positions-array" count="{3 * len(vertices)}">{positions}</float_array>
          <technique_common>
            <accessor source="#l_prism-positions-array" count="{len(vertices)}" stride="3">
              <param name="X" type="float"/>
              <param name="Y" type="float"/>
              <param name="Z" type="float"/>
            </accessor>
          </technique_common>
        </source>
        <vertices id="l_prism-vertices">
          <input semantic="POSITION" source="#l_prism-positions"/>
        </vertices>
        <triangles count="{len(triangles)}">
          <input semantic="VERTEX" source="#l_prism-vertices" offset="0"/>
          <p>{indices}</p>
        </triangles>
      </mesh>
    </geometry>
  </library_geometries>
  <library_visual_scenes>
    <visual_scene id="scene" name="scene">
      <node id="l_prism-node" name="l_prism">
        <instance_geometry url="#l_prism"/>
      </node>
    </visual_scene>
  </library_visual_scenes>
  <scene>
    <instance_visual_scene url="#scene"/>
  </scene>
</COLLADA>
"""
    with open(os.path.join(HERE, name), "w") as f:
        f.write(text)


write_ascii_stl("cube.stl", cube_facets())
write_binary_stl("cube_binary.stl", cube_facets())
write_obj("cube.obj")
write_dae("l_prism.dae")
write_ascii_stl("open_box.stl", cube_facets(top="missing"))
write_ascii_stl("flipped_top.stl", cube_facets(top="inward"))
with open(os.path.join(HERE, "not_a_mesh.stl"), "w") as f:
    f.write("This file is not a mesh.\n")

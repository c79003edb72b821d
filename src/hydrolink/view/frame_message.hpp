// One frame as the viewer's page receives it: a binary message, little-endian, every array
// 4-byte aligned so that the page reads it through typed arrays without copying:
//
//   offset  0  char[4]    "HLF1"
//           4  uint32     n, fluid particles
//           8  float64    simulated time, s
//          16  float32    particle radius, m
//          20  uint32     nv, body surface vertices
//          24  uint32     nt, body surface triangles
//          28  uint32     0 (reserved)
//          32  float32    positions, 3 n (m, world frame, z up)
//                float32    speed, n (m/s)
//                uint32     phase, n (the index of the particle's <fluid>)
//                float32    vertices, 3 nv (world frame)
//                uint32     triangles, 3 nt (vertex indices)
//                int32      body, nt (0: static model, k + 1: moving link k)
#pragma once

#include "hydrolink/io/vtk_read.hpp"

#include <string>

namespace hydrolink::view {

std::string encode_frame(double time, const io::FluidFrame &fluid, const io::SurfaceFrame &bodies);

}  // namespace hydrolink::view

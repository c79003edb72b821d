// One frame as the viewer's page receives it (GET /api/frame/K of a replay, each binary
// WebSocket message of a live run): little-endian, every array 4-byte aligned so that the page
// reads it through typed arrays without copying:
//
//   offset  0  char[4]    "HLF3"
//           4  uint32     n, fluid particles
//           8  float64    simulated time, s
//          16  float32    particle radius, m
//          20  uint32     nv, body surface vertices
//          24  uint32     nt, body surface triangles
//          28  uint32     flags: bit 0 a live run, bit 1 paused by a viewer
//          32  float32    real-time factor of the run so far (live; 0 in a replay)
//          36  uint32     ns, solid particles
//          40  float32    positions, 3 n (m, world frame, z up)
//                float32    speed, n (m/s)
//                float32    pressure, n (Pa)
//                float32    density, n (kg/m^3)
//                uint32     phase, n (the index of the particle's <fluid>)
//                float32    vertices, 3 nv (world frame)
//                uint32     triangles, 3 nt (vertex indices)
//                int32      body, nt (0: static model, k + 1: moving link k)
//                float32    solid positions, 3 ns (world frame, id order)
//                float32    von Mises stress, ns (Pa)
//                uint32     solid, ns (the index of the particle's <solid>)
#pragma once

#include "hydrolink/io/frames.hpp"
#include "hydrolink/io/snapshot.hpp"

#include <string>

namespace hydrolink::view {

struct RunStatus {
  bool live = false, paused = false;
  double real_time_factor = 0.0;
};

// `particle_radius`: of the fluid and the solids alike (a world may have only solids).
std::string encode_frame(double time, double particle_radius, const io::FluidFrame &fluid,
                         const io::SurfaceFrame &bodies, const io::SolidParticles &solids,
                         const RunStatus &status = {});

}  // namespace hydrolink::view

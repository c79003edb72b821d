// One frame's content in memory: what the VTK frames hold (io/vtk_read reads them back) and what
// the viewer's messages carry (view/frame_message).
#pragma once

#include "hydrolink/sph/particles.hpp"
#include "hydrolink/types.hpp"

#include <array>
#include <cstdint>
#include <vector>

namespace hydrolink::io {

// Fluid particles; read from a file, in id order as written.
struct FluidFrame {
  double time = 0.0;
  double particle_radius = 0.0;  // 0 when the title does not say (files of older versions)
  std::vector<Vec3f> x, v;
  std::vector<float> density, pressure;
  std::vector<std::int32_t> id, phase;
};

// Body surfaces in world coordinates; body[t] is 0 for static models, k + 1 for moving link k.
struct SurfaceFrame {
  double time = 0.0;
  std::vector<Vec3f> vertices;
  std::vector<std::array<std::int32_t, 3>> triangles;
  std::vector<std::int32_t> body;
};

// The particles as they are stored (not sorted by id).
FluidFrame fluid_frame(const sph::FluidParticles &particles, double time, double particle_radius);

}  // namespace hydrolink::io

// Reads back the legacy VTK frames that io/vtk and io/bodies_vtk write, and only that layout
// (VTK file format documentation, "Simple Legacy Formats": text keywords, big-endian binary
// arrays). A file that is not such a frame throws InputError naming the file and what is wrong.
#pragma once

#include "hydrolink/types.hpp"

#include <array>
#include <cstdint>
#include <filesystem>
#include <vector>

namespace hydrolink::io {

// A fluid frame, particles in id order as written.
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

FluidFrame read_fluid_vtk(const std::filesystem::path &file);
SurfaceFrame read_bodies_vtk(const std::filesystem::path &file);

}  // namespace hydrolink::io

// Legacy VTK (version 3.0, binary, big-endian) polydata of body surfaces, so that ParaView
// draws the bodies next to the fluid frames of io/vtk: points as float in world coordinates,
// triangles as POLYGONS, and cell data `body` (int) telling which body each triangle belongs to.
#pragma once

#include "hydrolink/scene/world_config.hpp"

#include <cstdint>
#include <filesystem>
#include <span>

namespace hydrolink::io {

// One surface to write: `mesh` (in its own frame, not owned) placed at `pose` in the world.
struct SurfacePart {
  const scene::TriangleMesh *mesh;
  scene::Pose pose;
  std::int32_t body;  // written for each of the part's triangles
};

// Writes all parts into one file, their vertices numbered part after part; the time goes into
// the title, as in the fluid frames.
void write_bodies_vtk(const std::filesystem::path &file, std::span<const SurfacePart> parts,
                      double time);

}  // namespace hydrolink::io

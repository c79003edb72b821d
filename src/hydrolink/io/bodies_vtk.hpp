// Legacy VTK (version 3.0, binary, big-endian) polydata of body surfaces, so that ParaView
// draws the bodies next to the fluid frames of io/vtk: points as float in world coordinates,
// triangles as POLYGONS, and cell data `body` (int) telling which body each triangle belongs to.
#pragma once

#include "hydrolink/io/frames.hpp"

#include <filesystem>

namespace hydrolink::io {

// The time goes into the title, as in the fluid frames.
void write_bodies_vtk(const std::filesystem::path &file, const SurfaceFrame &surfaces);

}  // namespace hydrolink::io

// Houdini's classic binary geometry (.bgeo, "Bgeo" version 5, big-endian) of the fluid
// particles, as partio and Houdini read it: points only, with the same point attributes as the
// VTK frames (velocity, density, pressure, id, phase) and the frame time as a detail attribute.
// Particles are written in id order.
#pragma once

#include "hydrolink/sph/particles.hpp"

#include <filesystem>

namespace hydrolink::io {

void write_fluid_bgeo(const std::filesystem::path &file, const sph::FluidParticles &p, double time);

}  // namespace hydrolink::io

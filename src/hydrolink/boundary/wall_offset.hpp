// Where to put the boundary particles relative to the collision surface.
//
// With Akinci's volumes a single boundary layer weighs as much as a full half-space at the
// layer itself, so a fluid at rest density keeps its outer particles a distance z0 > r from the
// layer (about 2.2 r for the cubic kernel). Placing the layer z0 - r below the real surface puts
// the fluid's edge (outer centres plus one radius) on the surface: the displaced volume, and
// with it buoyancy, is that of the real shape.
#pragma once

#include "hydrolink/sph/kernel.hpp"

namespace hydrolink::boundary {

// z0 - r for a flat wall: solves rho_fluid(z0) + rho_wall(z0) = rho0 for the first layer of
// a cubic fluid lattice of spacing `diameter` above a square boundary lattice of spacing `spacing`.
double wall_offset(const sph::AnyKernel &kernel, double diameter, double spacing);

// Sum of W over a square boundary lattice of spacing `spacing`, seen from a height z above it.
double layer_weight(const sph::AnyKernel &kernel, double spacing, double z);

}  // namespace hydrolink::boundary

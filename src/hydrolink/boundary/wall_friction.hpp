// How strongly the boundary particles must hold a viscous fluid for a wall to be no-slip.
//
// The viscosity's wall term (sph/forces/viscosity.hpp) lets each boundary particle stand in for
// fluid of mass rho0 V_b moving with the wall. Akinci's volumes V_b make one layer weigh as much
// as a half-space of fluid for the density, but its moments are not the half-space's: in a linear
// shear u = gamma (z - z_s) that vanishes at the wall's surface z_s, the first fluid layer gets
// only about a third of the wall stress mu gamma from the layer (cubic kernel, boundary spacing
// 0.8 of the particle diameter), so viscous fluids slip along walls and bodies. The scale below
// multiplies the wall term so that a flat wall gives that layer exactly mu gamma: the linear
// profile with no slip at the surface is then a steady state of the wall term, as a continuum
// no-slip wall makes it; <wall_friction>no_slip</wall_friction> applies it. It is derived once,
// from the kernel and the two lattices, as wall_offset() is, and averaged over where the fluid
// particle sits above the boundary lattice.
#pragma once

#include "hydrolink/sph/kernel.hpp"

namespace hydrolink::boundary {

// For a cubic fluid lattice of spacing `diameter` above a square boundary lattice of spacing
// `spacing`, placed wall_offset() below the surface.
double wall_friction_scale(const sph::AnyKernel &kernel, double diameter, double spacing);

}  // namespace hydrolink::boundary

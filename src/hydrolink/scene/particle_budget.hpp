// How many fluid particles a world's blocks hold, and the load-time refusal of a world that
// holds more than its <max_particles> or than the machine's memory takes.
#pragma once

#include "hydrolink/scene/world_config.hpp"

namespace hydrolink::scene {

// Peak memory per fluid particle, measured: dam_break_7k and dam_break_59k peak at 55 and 103 MB
// (particles, neighbour lists, solver state, boundary), about 0.9 kB per fluid particle more.
// The walls' boundary particles come on top; they scale with the walls' area, not the fluid's.
inline constexpr double kBytesPerParticle = 1000.0;

// Lattice points of a block (spacing d, the outer ones d / 2 inside its faces) on each axis, as
// doubles: a mistyped block may hold more than an int counts.
Vec3 lattice_points(const Block &block, double d);

// Throws InputError, at <max_particles> or the plugin, when the blocks hold more lattice points
// than config.max_particles, or more than the machine's available memory takes.
void check_particle_budget(const WorldConfig &config);

}  // namespace hydrolink::scene

// How many fluid particles a world's blocks hold, and the load-time refusal of a world that
// holds more than its <max_particles> or than the machine's memory takes.
#pragma once

#include "hydrolink/scene/world_config.hpp"

namespace hydrolink::scene {

// Lattice points of a block (spacing d, the outer ones d / 2 inside its faces) on each axis, as
// doubles: a mistyped block may hold more than an int counts.
Vec3 lattice_points(const Block &block, double d);

// Throws InputError, at <max_particles> or the plugin, when the blocks hold more lattice points
// than config.max_particles, or more than the machine's available memory takes.
void check_particle_budget(const WorldConfig &config);

}  // namespace hydrolink::scene

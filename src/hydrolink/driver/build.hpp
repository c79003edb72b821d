// Turns a WorldConfig into a runnable world: the fluid model and its particles on their
// lattice, and the static boundary particles.
#pragma once

#include "hydrolink/boundary/static_boundary.hpp"
#include "hydrolink/scene/world_config.hpp"
#include "hydrolink/sph/simulation.hpp"

#include <memory>

namespace hydrolink::driver {

struct World {
  scene::WorldConfig config;
  boundary::StaticBoundary boundary;
  sph::Simulation fluid;
  std::size_t removed_particles = 0;  // fluid lattice points inside or on a static collision

  sph::BoundaryView boundary_view() const {
    return {boundary.x(), boundary.volume(), &boundary.grid()};
  }
};

// Boundary particles are this many fluid particle diameters apart.
inline constexpr double kBoundarySpacing = 0.8;

sph::FluidModel make_fluid_model(const scene::WorldConfig &config);

// Throws scene::InputError when the configuration cannot be run (e.g. no fluid particle left).
std::unique_ptr<World> build_world(const scene::WorldConfig &config);

}  // namespace hydrolink::driver

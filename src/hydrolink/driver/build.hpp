// Turns a WorldConfig into a runnable world: the fluid model and its particles on their
// lattice, the boundary particles of static walls and moving links, and the rigid world.
#pragma once

#include "hydrolink/boundary/boundary_set.hpp"
#include "hydrolink/boundary/solid_contact.hpp"
#include "hydrolink/control/controllers.hpp"
#include "hydrolink/coupling/exchange.hpp"
#include "hydrolink/coupling/solid_carriage.hpp"
#include "hydrolink/rigid/rigid_world.hpp"
#include "hydrolink/scene/world_config.hpp"
#include "hydrolink/sph/elastic/elastic_solids.hpp"
#include "hydrolink/sph/simulation.hpp"

#include <memory>

namespace hydrolink::driver {

struct World {
  scene::WorldConfig config;
  boundary::BoundarySet boundary;
  sph::Simulation fluid;
  coupling::EmittersAndSinks flow;  // the fluid's inflow and outflow
  std::unique_ptr<rigid::RigidWorld> rigid;  // null when no model moves
  control::Controllers controllers;
  coupling::Exchange exchange;
  std::size_t removed_by_walls = 0;  // fluid lattice points inside or on a static collision
  std::size_t removed_by_links = 0;  // ... on a moving link at its initial pose
  std::size_t removed_by_solids = 0;  // ... inside a solid
  sph::ElasticSolids solids;
  coupling::SolidCarriage carriage;  // the solid particles links carry
  double solid_seconds = 0.0;  // wall-clock, in the solids' steps

  // One exchange no longer than max_dt: the fluid step, the solids' step over the same dt
  // (under the fluid's impulse on each of their particles, against the static walls and the
  // links, those a link carries where it has them), and the rigid sub-steps under the fluid's
  // wrenches and the solids' reactions (of carried particles and contacts).
  const sph::StepStats &step(double max_dt);

  boundary::WallContact static_walls{};  // the static collisions' distance queries
  boundary::WallContact solid_walls{};   // ... and the links', for the solids' contacts
  std::vector<Vec3> fluid_impulse{};    // scratch of step(), per solid particle

 private:
  // max_dt, or less where the solids need it (their CFL condition, their approach to walls, the
  // links that carry them).
  double solids_time_step(double max_dt) const;
  void step_solids(double dt);
  // The links as the rigid engine has them: with the solid particles they carry.
  const std::vector<scene::Link> &loaded_links() const {
    return carriage.loaded_links().empty() ? config.links : carriage.loaded_links();
  }
};

// Boundary particles are this many fluid particle diameters apart.
inline constexpr double kBoundarySpacing = 0.8;

// Throws InputError when the configuration cannot be run (e.g. no fluid particle left).
std::unique_ptr<World> build_world(const scene::WorldConfig &config);

}  // namespace hydrolink::driver

#include "hydrolink/coupling/exchange.hpp"

#include <chrono>

namespace hydrolink::coupling {

rigid::Wrench wrench_of(const sph::BoundaryImpulse &impulse, const rigid::Vec3 &center_of_mass,
                        double dt) {
  // The angular impulse is about the world origin; about c it is L - c x J.
  return {impulse.linear / dt, (impulse.angular - center_of_mass.cross(impulse.linear)) / dt};
}

const sph::StepStats &exchange(sph::Simulation &fluid, boundary::BoundarySet &boundary,
                               rigid::RigidWorld *rigid, ExchangeState &state, double max_dt) {
  using Clock = std::chrono::steady_clock;
  const auto seconds = [](Clock::time_point a, Clock::time_point b) {
    return std::chrono::duration<double>(b - a).count();
  };
  const auto start = Clock::now();
  if (rigid) rigid->read_links(state.links);
  boundary.update(state.links, fluid.particles().x);
  const auto fluid_start = Clock::now();
  const sph::StepStats &stats = fluid.step(boundary.view(), max_dt);
  const auto fluid_end = Clock::now();
  const std::vector<sph::BoundaryImpulse> &impulses = fluid.boundary_impulses();
  state.wrenches.resize(state.links.size());
  for (std::size_t k = 0; k < state.links.size(); ++k)
    state.wrenches[k] = wrench_of(impulses[k + 1], state.links[k].center_of_mass, stats.dt);
  if (rigid) rigid->advance(stats.dt, state.wrenches);
  state.coupling_seconds += seconds(start, fluid_start) + seconds(fluid_end, Clock::now());
  return stats;
}

}  // namespace hydrolink::coupling

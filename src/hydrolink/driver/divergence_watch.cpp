#include "hydrolink/driver/divergence_watch.hpp"

#include "hydrolink/sph/parallel.hpp"
#include "hydrolink/sph/time_step.hpp"

#include <fmt/format.h>

#include <atomic>
#include <cmath>
#include <cstdint>

namespace hydrolink::driver {

namespace {

// Of particle i, J.
double kinetic_energy(const sph::FluidParticles &p, std::size_t i) {
  return 0.5 * double(p.mass[i]) * double(p.v[i].squaredNorm());
}

// The energy of `mass` falling one particle radius (in at least 1 m/s^2 of gravity), J.
double one_radius_fall(const World &world, double mass) {
  return mass * std::max(double(world.fluid.model().gravity.norm()), 1.0) *
         world.fluid.model().particle_radius;
}

}  // namespace

DivergenceWatch::DivergenceWatch(const World &world) {
  const Energies start = measure(world);
  start_energy_window(world, start);
  budget_start_ = start.mechanical;
}

void DivergenceWatch::start_energy_window(const World &world, const Energies &now) {
  window_energy_ = now.kinetic;
  window_start_ = world.fluid.time();
  window_supply_ = 0.0;
  noise_ = one_radius_fall(world, now.mass);
}

DivergenceWatch::Energies DivergenceWatch::measure(const World &world) {
  const sph::FluidParticles &p = world.fluid.particles();
  const Vec3 g = world.fluid.model().gravity.cast<double>();
  // The walls' work in pushing the fluid out by a particle radius, r times the integral of the
  // pressure over the walls: the particles with a boundary neighbour lie in two layers within
  // the kernel's reach of a wall, each covering (2 r)^2 of it. Not before the first step, which
  // finds the neighbours.
  const sph::Neighbors &n = world.fluid.neighbors();
  const bool neighbours = n.boundary.particle_count() == p.size();
  const double r = world.fluid.model().particle_radius;
  // In one pass: gravity's power (its work over the advection x += dt v is dt times it,
  // exactly), the kinetic and the mechanical energy, the mass and the pressure at the walls.
  using Sums = Eigen::Matrix<double, 5, 1>;
  const Sums sums = sph::deterministic_sum(p.size(), [&](std::size_t i) {
    const bool at_wall = neighbours && !n.boundary.of(i).empty();
    return (Sums() << double(p.mass[i]) * g.dot(p.v[i].cast<double>()), kinetic_energy(p, i),
            sph::mechanical_energy(p, i, g), double(p.mass[i]),
            at_wall ? std::max(double(p.pressure[i]), 0.0) : 0.0)
        .finished();
  });
  Energies e{sums[1], sums[2], sums[0], 0.0, sums[3], 2.0 * r * r * r * sums[4]};
  // The bodies' work: the impulse each one exchanged with the fluid, times its velocity.
  const std::vector<sph::BoundaryImpulse> &impulses = world.fluid.boundary_impulses();
  for (std::size_t k = 0; k < world.exchange.links.size() && k + 1 < impulses.size(); ++k) {
    const rigid::LinkState &link = world.exchange.links[k];
    const sph::BoundaryImpulse &j = impulses[k + 1];
    const Vec3 about_com = j.angular - link.center_of_mass.cross(j.linear);
    e.body_work += std::abs(j.linear.dot(link.linear_velocity)) +
                   std::abs(about_com.dot(link.angular_velocity));
  }
  // ... and each solid particle's.
  const std::vector<Vec3> &each = world.fluid.particle_impulses();
  const std::span<const Vec3f> solid_v = world.boundary.solids().velocity();
  for (std::size_t i = 0; i < each.size() && i < solid_v.size(); ++i)
    e.body_work += std::abs(each[i].dot(solid_v[i].cast<double>()));
  return e;
}

void DivergenceWatch::check(const World &world, const sph::StepStats &stats) {
  check_walls(world);
  check_solid_walls(world);
  const Energies now = measure(world);
  check_energy(world, stats, now);
  check_energy_budget(world, stats, now);
  check_time_step(world, stats);
}

// Only particles with a static boundary neighbour are tested: the CFL condition moves a
// particle less than a diameter per step, so none gets deeper than the wall layer's support
// without being seen here first.
void DivergenceWatch::check_walls(const World &world) const {
  const boundary::WallContact &walls = world.static_walls;
  if (walls.empty()) return;
  const sph::FluidParticles &p = world.fluid.particles();
  const sph::BoundaryView view = world.boundary.view();
  const sph::Neighbors &n = world.fluid.neighbors();
  const double r = world.fluid.model().particle_radius;
  const auto count = static_cast<std::int64_t>(p.size());
  std::atomic<std::int64_t> first{count};  // smallest offending index: thread-count independent
#pragma omp parallel for schedule(static)
  for (std::int64_t i = 0; i < count; ++i) {
    bool near_wall = false;
    for (const sph::BoundaryPair &q : n.boundary.of(i)) near_wall |= view.owner[q.b] == 0;
    if (!near_wall) continue;
    if (walls.first_holding(p.x[i].cast<double>(), r) == walls.size()) continue;
    std::int64_t seen = first.load();
    while (i < seen && !first.compare_exchange_weak(seen, i)) {
    }
  }
  if (first.load() == count) return;
  const std::int64_t i = first.load();
  throw_inside(world, fmt::format("fluid particle {}", p.id[i]), p.x[i].cast<double>());
}

// Free solid particles: the walls keep them a radius out, so one a radius inside has gone
// through (a step too long for its speed).
void DivergenceWatch::check_solid_walls(const World &world) const {
  const boundary::WallContact &walls = world.static_walls;
  if (walls.empty()) return;
  const sph::ElasticSolids &s = world.solids;
  const double r = world.fluid.model().particle_radius;
  for (std::size_t i = 0; i < s.size(); ++i)
    if (!s.held()[i] && walls.first_holding(s.x()[i], r) < walls.size())
      throw_inside(world,
                   fmt::format("particle {} of solid '{}'", i - s.bodies()[s.body_of()[i]].first,
                               s.bodies()[s.body_of()[i]].name),
                   s.x()[i]);
}

void DivergenceWatch::throw_inside(const World &world, const std::string &what,
                                   const Vec3 &x) const {
  const double r = world.fluid.model().particle_radius;
  const std::size_t k = world.static_walls.first_holding(x, r);
  const scene::Collision &c = world.config.static_collisions[k];
  throw sph::DivergenceError(
      world.fluid.time(), "wall",
      fmt::format("{} at ({:.4g}, {:.4g}, {:.4g}) m is {:.3g} m inside the static collision '{}' "
                  "of model '{}' ({}), deeper than one particle radius ({:.3g} m)",
                  what, x.x(), x.y(), x.z(), world.static_walls.depth(k, x), c.name, c.model,
                  c.location, r));
}

// Within each window: the kinetic energy may grow by what gravity, the bodies, the emitters and
// the forces (StepStats::forces_work) supplied (with a factor of two for the pressure solve's
// own error), by half of what it was at the window's start, and by the energy of the whole fluid
// falling one particle radius (the floor below which motion is noise). Checked every step, so a
// violent blow-up stops at once.
void DivergenceWatch::check_energy(const World &world, const sph::StepStats &stats,
                                   const Energies &now) {
  if (world.fluid.time() - window_start_ >= kEnergyWindow) start_energy_window(world, now);
  // What the emitters brought in at the exchange's start counts as supplied.
  const double supply = stats.dt * now.gravity_power + world.flow.emitted_energy() +
                        stats.forces_work + now.body_work;
  window_supply_ += std::max(supply, 0.0);
  const double energy = now.kinetic;
  const double allowed = 1.5 * window_energy_ + 2.0 * window_supply_ + noise_;
  if (energy > allowed)
    throw sph::DivergenceError(
        world.fluid.time(), "energy",
        fmt::format("the fluid's kinetic energy rose from {:.4g} J to {:.4g} J in {:.3g} s, while "
                    "gravity, the moving bodies and the forces supplied at most {:.4g} J",
                    window_energy_, energy, world.fluid.time() - window_start_, window_supply_));
}

// Over the whole run: the fluid's mechanical energy may exceed its start by twice what the bodies
// and the forces supplied, plus what settling off the initial lattice releases: the energy of
// the most fluid the run held falling one particle radius, and the walls pushing the fluid out
// by half a radius (the Akinci walls hold it a little farther off than the lattice put it; in a
// narrow tank that lifts the water by several radii). The emitters', sinks' and escape floor's
// inflow and outflow are booked exactly, so a particle that leaves still counts. Gravity
// supplies nothing here (it turns potential into kinetic energy), and the fluid on its own only
// loses energy, so a blow-up too slow for the windows of check_energy (growing by less than half
// of a window's start in each) still exhausts this budget.
void DivergenceWatch::check_energy_budget(const World &world, const sph::StepStats &stats,
                                          const Energies &now) {
  budget_flow_ += world.flow.flow_energy();
  budget_supply_ += now.body_work + std::max(stats.forces_work, 0.0);
  budget_mass_ = std::max(budget_mass_, now.mass);
  budget_wall_work_ = std::max(budget_wall_work_, now.wall_work);
  const double settling = one_radius_fall(world, budget_mass_) + 0.5 * budget_wall_work_;
  const double gained = now.mechanical - budget_start_ - budget_flow_;
  if (gained > 2.0 * budget_supply_ + settling)
    throw sph::DivergenceError(
        world.fluid.time(), "energy budget",
        fmt::format("the fluid has gained {:.4g} J of mechanical energy since the start, while "
                    "the moving bodies and the forces supplied at most {:.4g} J (allowed: twice "
                    "that plus {:.4g} J for settling)",
                    gained, budget_supply_, settling));
}

// Counts only steps that the CFL condition wanted shorter than min_time_step: a world may set
// min_time_step = max_time_step on purpose.
void DivergenceWatch::check_time_step(const World &world, const sph::StepStats &stats) {
  const double min_dt = world.fluid.model().min_time_step;
  // Steps shortened to land on an output frame neither count nor break the run of steps.
  if (stats.limited_by == sph::TimeStepBound::min_time_step)
    ++stuck_steps_;
  else if (stats.limited_by != sph::TimeStepBound::output)
    stuck_steps_ = 0;
  if (stuck_steps_ < kStuckSteps) return;
  throw sph::DivergenceError(
      world.fluid.time(), "time step",
      fmt::format("the time step has been held at min_time_step = {:.3g} s for {} steps in a row: "
                  "something moves faster than cfl * 2 r / min_time_step = {:.4g} m/s (fluid "
                  "or a moving body)",
                  min_dt, stuck_steps_, world.fluid.model().speed_limit()));
}

}  // namespace hydrolink::driver

#include "hydrolink/sph/simulation.hpp"

#include "hydrolink/sph/density.hpp"
#include "hydrolink/sph/mass_ratio.hpp"
#include "hydrolink/sph/solvers/registry.hpp"
#include "hydrolink/sph/time_step.hpp"

#include <limits>
#include <stdexcept>
#include <tuple>

namespace hydrolink::sph {

Simulation::Simulation(FluidModel model, FluidParticles particles)
    : model_(std::move(model)),
      particles_(std::move(particles)),
      solver_(pressure_solver(model_.solver).make(model_, particles_)),
      forces_(make_forces(model_)),
      grid_(model_.support()),
      equal_masses_(all_equal(particles_.mass)),
      dt_(model_.max_time_step),
      next_id_(static_cast<std::int64_t>(particles_.size())) {
  slot_.neighbours = profile_.add("neighbours");
  slot_.density = profile_.add("density");
  slot_.divergence_solve = profile_.add("divergence solve");
  slot_.gravity = profile_.add("gravity");
  for (const auto &f : forces_) slot_.forces.push_back(profile_.add(std::string(f->name())));
  slot_.time_step = profile_.add("time step");
  slot_.predict = profile_.add("predict velocity");
  slot_.density_solve = profile_.add("density solve");
  slot_.boundary_reactions = profile_.add("boundary reactions");
  slot_.advect = profile_.add("advect");
}

void Simulation::restore(FluidParticles particles, const Clock &clock) {
  particles_ = std::move(particles);
  equal_masses_ = all_equal(particles_.mass);
  time_ = clock.time;
  dt_ = clock.dt;
  steps_ = clock.steps;
  next_id_ = clock.next_id;
}

void Simulation::add_particles(const FluidParticles &added) {
  if (added.size() == 0) return;
  if (next_id_ + static_cast<std::int64_t>(added.size()) > std::numeric_limits<std::int32_t>::max())
    throw std::overflow_error("more than 2^31 particles have entered the fluid: ids run out");
  const std::size_t n = particles_.size() + added.size();
  std::apply([&](auto &...to) {
    std::apply([&](const auto &...from) { (to.insert(to.end(), from.begin(), from.end()), ...); },
               added.arrays());
  }, particles_.arrays());
  for (std::size_t i = n - added.size(); i < n; ++i)
    particles_.id[i] = static_cast<std::int32_t>(next_id_++);
  for (Stage *s : stages()) s->resize(n);
  equal_masses_ = all_equal(particles_.mass);
}

void Simulation::remove_particles(const std::vector<bool> &remove) {
  const std::size_t n = particles_.size();
  const std::vector<std::uint32_t> keep = particles_.remove_if(remove);
  if (keep.size() == n) return;
  for (Stage *s : stages()) s->permute(keep);
  equal_masses_ = all_equal(particles_.mass);
}

void Simulation::sort_and_find_neighbors(const BoundaryView &boundary) {
  // Re-sorting every step keeps each cell a contiguous range; the order barely changes from
  // one step to the next, so the radix sort and the permutation are cheap.
  const std::vector<std::uint32_t> order = grid_.sort_order(particles_.x);
  particles_.permute(order);
  for (Stage *s : stages()) s->permute(order);
  grid_.index(particles_.x);
  std::visit(
      [&](const auto &kernel) {
        find_neighbors(kernel, particles_.x, particles_.mass, grid_, boundary, neighbors_);
      },
      model_.kernel);
}

void Simulation::add_gravity() {
  FluidParticles &p = particles_;
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < p.size(); ++i) p.a[i] = model_.gravity;
}

void Simulation::predict_velocity(const StepContext &ctx) {
  FluidParticles &p = particles_;
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < p.size(); ++i) p.v[i] += ctx.dt * p.a[i];
}

void Simulation::sum_boundary_impulses(const StepContext &ctx) {
  reactions_.reset(ctx.boundary);
  for (const Stage *s : stages()) s->add_boundary_reaction(ctx, reactions_);
}

void Simulation::advect(const StepContext &ctx) {
  FluidParticles &p = particles_;
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < p.size(); ++i) p.x[i] += ctx.dt * p.v[i];
}

const StepStats &Simulation::step(const BoundaryView &boundary, double max_dt,
                                  TimeStepBound limit) {
  stats_ = {};
  StepContext ctx{model_, particles_, neighbors_, boundary,
                  work_,  stats_,     dt_,        0.0f,     equal_masses_};
  Profile &t = profile_;
  t.time(slot_.neighbours, [&] { sort_and_find_neighbors(boundary); });
  t.time(slot_.density, [&] { compute_density(ctx); });
  t.time(slot_.divergence_solve, [&] { solver_->solve_divergence(ctx); });
  t.time(slot_.gravity, [&] { add_gravity(); });
  for (std::size_t k = 0; k < forces_.size(); ++k)
    t.time(slot_.forces[k], [&] { forces_[k]->apply(ctx); });
  t.time(slot_.time_step, [&] {
    ctx.dt =
        choose_time_step(ctx, solver_->max_time_step(), static_cast<float>(max_dt), limit, time_);
  });
  t.time(slot_.predict, [&] { predict_velocity(ctx); });
  for (std::size_t k = 0; k < forces_.size(); ++k)
    t.time(slot_.forces[k], [&] { forces_[k]->correct_velocity(ctx); });
  t.time(slot_.density_solve, [&] { solver_->solve_density(ctx); });
  t.time(slot_.boundary_reactions, [&] { sum_boundary_impulses(ctx); });
  t.time(slot_.advect, [&] { advect(ctx); });

  dt_ = ctx.dt;
  stats_.dt = ctx.dt;
  time_ += ctx.dt;
  ++steps_;
  return stats_;
}

}  // namespace hydrolink::sph

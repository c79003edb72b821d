// One fluid simulation: immutable model, mutable particle state, the stages that own their data
// (the pressure solver and the forces the world turns on), and a step that reads as the list of
// its stages, each timed. No global state: any number of simulations can live in one process.
#pragma once

#include "hydrolink/sph/boundary_impulse.hpp"
#include "hydrolink/sph/boundary_view.hpp"
#include "hydrolink/sph/cell_grid.hpp"
#include "hydrolink/sph/forces/force.hpp"
#include "hydrolink/sph/model.hpp"
#include "hydrolink/sph/neighbors.hpp"
#include "hydrolink/sph/particles.hpp"
#include "hydrolink/sph/profile.hpp"
#include "hydrolink/sph/solvers/pressure_solver.hpp"
#include "hydrolink/sph/step_context.hpp"

#include <cstdint>
#include <memory>
#include <type_traits>
#include <vector>

namespace hydrolink::sph {

class Simulation {
 public:
  // Throws InputError when the solver cannot run the model (e.g. WCSPH without a speed of
  // sound).
  Simulation(FluidModel model, FluidParticles particles);

  // Where the run stands: with the particles and the stages' state, all a step depends on
  // (checkpoints).
  struct Clock {
    double time = 0.0;
    float dt = 0.0f;  // the last step's, the next step's first guess
    std::size_t steps = 0;
    std::int64_t next_id = 0;  // the id the next particle to enter gets: ids are never reused
  };
  Clock clock() const { return {time_, dt_, steps_, next_id_}; }
  // The stages that carry state, solver first: what checkpoints save.
  std::vector<const Stage *> stages() const { return stages_of(*this); }
  std::vector<Stage *> stages() { return stages_of(*this); }
  void restore(FluidParticles particles, const Clock &clock);

  // Particles enter (emitters) and leave (sinks) between steps; the stages' arrays follow. Added
  // particles get fresh ids, in their order in `added`, and the stages' carried state zero.
  void add_particles(const FluidParticles &added);
  void remove_particles(const std::vector<bool> &remove);
  // The particles, to move between steps (emitters drive those in their nozzles).
  FluidParticles &particles_between_steps() { return particles_; }

  // Advances by one step no longer than max_dt, a limit of kind `limit` (StepStats::limited_by
  // names it when it decides). Throws DivergenceError.
  const StepStats &step(const BoundaryView &boundary, double max_dt,
                        TimeStepBound limit = TimeStepBound::output);

  const FluidModel &model() const { return model_; }
  const FluidParticles &particles() const { return particles_; }
  const Neighbors &neighbors() const { return neighbors_; }
  const PressureSolver &solver() const { return *solver_; }
  const std::vector<std::unique_ptr<Force>> &forces() const { return forces_; }
  // What the fluid exerted on each boundary owner in the last step (see BoundaryView::owner);
  // zero for the owners that do not react (BoundaryView::reacting).
  const std::vector<BoundaryImpulse> &boundary_impulses() const { return reactions_.owners; }
  // ... and on each particle of BoundaryView::each, in order.
  const std::vector<Vec3> &particle_impulses() const { return reactions_.each; }
  // Seconds spent in each stage so far.
  const Profile &profile() const { return profile_; }
  double time() const { return time_; }
  std::size_t steps() const { return steps_; }

 private:
  template <class Self, class StagePtr = std::conditional_t<std::is_const_v<Self>, const Stage *,
                                                           Stage *>>
  static std::vector<StagePtr> stages_of(Self &self) {
    std::vector<StagePtr> out{self.solver_.get()};
    for (const auto &f : self.forces_) out.push_back(f.get());
    return out;
  }
  void sort_and_find_neighbors(const BoundaryView &boundary);
  void add_gravity();
  void predict_velocity(const StepContext &ctx);
  void sum_boundary_impulses(const StepContext &ctx);
  void advect(const StepContext &ctx);

  FluidModel model_;
  FluidParticles particles_;
  std::unique_ptr<PressureSolver> solver_;
  std::vector<std::unique_ptr<Force>> forces_;
  CellGrid grid_;
  Neighbors neighbors_;
  Workspace work_;
  StepStats stats_;
  BoundaryReactions reactions_;
  Profile profile_;
  // Profile slots of the stages, in the order the step runs them.
  struct Slots {
    std::size_t neighbours, density, divergence_solve, gravity;
    std::vector<std::size_t> forces;
    std::size_t time_step, predict, density_solve, boundary_reactions, advect;
  } slot_;
  double time_ = 0.0;
  bool equal_masses_;  // of the particles: the fast path of mass_ratio.hpp
  float dt_;
  std::size_t steps_ = 0;
  std::int64_t next_id_;
};

}  // namespace hydrolink::sph

// Everything a stage of the step reads or writes; the pipeline that runs the stages in order is
// Simulation::step().
#pragma once

#include "hydrolink/sph/boundary_view.hpp"
#include "hydrolink/sph/model.hpp"
#include "hydrolink/sph/neighbors.hpp"
#include "hydrolink/sph/particles.hpp"

#include <vector>

namespace hydrolink::sph {

// What the density stage finds for every particle and the stages after it read: recomputed
// every step (never carried across a reorder). A stage's own scratch is the stage's.
struct Workspace {
  std::vector<Vec3f> boundary_gradient;  // sum_b V_b grad W_ib
  std::vector<float> boundary_flux;      // sum_b V_b v_b . grad W_ib
  std::vector<std::uint16_t> neighbour_count;
};

// What decided a step's length (see choose_time_step).
// `solids`: the elastic solids' own bounds (their CFL condition, their approach to walls, the
// links that carry them), which the caller passes as its limit.
enum class TimeStepBound {
  cfl,
  max_time_step,
  gravity,
  capillary,
  solver,
  output,
  solids,
  min_time_step
};
inline constexpr std::size_t kTimeStepBounds = 8;
inline constexpr const char *kTimeStepBoundNames[kTimeStepBounds] = {
    "cfl", "max_time_step", "gravity", "capillary", "solver", "output", "solids", "min_time_step"};

struct StepStats {
  double dt = 0.0;
  TimeStepBound limited_by = TimeStepBound::max_time_step;
  int density_iterations = 0;
  int divergence_iterations = 0;
  // False when a solve stopped at its iteration cap above its tolerance.
  bool density_converged = true, divergence_converged = true;
  double density_error = 0.0;     // fraction, average, after the density solve
  double divergence_error = 0.0;  // fraction, average, after the divergence solve
  int viscosity_iterations = 0;   // of the implicit viscosity solve
  bool viscosity_converged = true;
  Vec3 air_impulse = Vec3::Zero();  // N s: the momentum the air drag gave the fluid
  // J: the work of the forces that can feed the fluid's motion (a wind), for the divergence
  // watch's energy budget.
  double forces_work = 0.0;
};

struct StepContext {
  const FluidModel &model;
  FluidParticles &particles;
  const Neighbors &neighbors;
  BoundaryView boundary;
  Workspace &work;
  StepStats &stats;
  float previous_dt;  // the last step's: what the stages before the time step stage use
  float dt;           // this step's, set by the time step stage (0 before it)
  bool equal_masses;  // every particle has the same mass (see mass_ratio.hpp)
};

}  // namespace hydrolink::sph

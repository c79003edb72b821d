// Everything a stage of the step reads or writes. Stages are free functions over it; the
// pipeline that calls them in order is Simulation::step().
#pragma once

#include "hydrolink/sph/boundary_view.hpp"
#include "hydrolink/sph/model.hpp"
#include "hydrolink/sph/neighbors.hpp"
#include "hydrolink/sph/particles.hpp"

#include <vector>

namespace hydrolink::sph {

// Per-step scratch arrays, recomputed every step (never carried across a reorder).
struct Workspace {
  std::vector<Vec3f> boundary_gradient;  // sum_b V_b grad W_ib
  std::vector<float> boundary_flux;      // sum_b V_b v_b . grad W_ib
  // What the boundary impulses are rebuilt from after the step: sum of dt * beta_i over every
  // application of pressure, and the velocity the viscosity stage saw.
  std::vector<float> pressure_impulse;
  std::vector<Vec3f> viscosity_velocity;
  std::vector<float> factor;             // DFSPH alpha_i (here without the rho_i factor)
  std::vector<float> residual;           // density error or density rate of the iteration
  std::vector<float> stiffness;          // p / rho^2 of the current iteration
  std::vector<Vec3f> velocity_change;    // XSPH
  std::vector<std::uint16_t> neighbour_count;
};

// What decided a step's length (see choose_time_step).
enum class TimeStepBound { cfl, max_time_step, gravity, solver, output, min_time_step };
inline constexpr std::size_t kTimeStepBounds = 6;
inline constexpr const char *kTimeStepBoundNames[kTimeStepBounds] = {
    "cfl", "max_time_step", "gravity", "solver", "output", "min_time_step"};

struct StepStats {
  double dt = 0.0;
  TimeStepBound limited_by = TimeStepBound::max_time_step;
  int density_iterations = 0;
  int divergence_iterations = 0;
  double density_error = 0.0;     // fraction, average, after the density solve
  double divergence_error = 0.0;  // fraction, average, after the divergence solve
};

struct StepContext {
  const FluidModel &model;
  FluidParticles &particles;
  const Neighbors &neighbors;
  BoundaryView boundary;
  Workspace &work;
  StepStats &stats;
  float dt;  // of the current step once the time step stage has run, else the previous one
};

}  // namespace hydrolink::sph

// The pressure stages of the step, one implementation per method (DFSPH, WCSPH). A solver is
// picked once per run; its stages loop over all particles, never branching on the method.
//
// Pressure is carried as stiffness beta_i = p_i / rho_i^2 and applied with the symmetric SPH
// pressure gradient and Akinci's boundary term (Akinci et al. 2012, eq. (10)):
//   dv_i = -dt [ sum_j m_j (beta_i + beta_j) grad W_ij + rho0_i beta_i sum_b V_b grad W_ib ]
#pragma once

#include "hydrolink/sph/step_context.hpp"

#include <limits>
#include <memory>
#include <vector>

namespace hydrolink::sph {

class PressureSolver {
 public:
  virtual ~PressureSolver() = default;
  // After the density stage, before the non-pressure forces.
  virtual void correct_divergence(StepContext &) {}
  // Largest time step the method allows, on top of the CFL condition.
  virtual float max_time_step(const FluidModel &) const {
    return std::numeric_limits<float>::max();
  }
  // After the velocity prediction: makes the velocities push the density back to rest, and
  // sets particles.pressure.
  virtual void correct_density(StepContext &ctx) = 0;
};

std::unique_ptr<PressureSolver> make_pressure_solver(PressureSolverKind kind);

// dv_i = -dt [...] as above, for the stiffness array beta.
void apply_stiffness(StepContext &ctx, const std::vector<float> &beta, float dt);

// Average of max(residual_i, 0) / rho0_i over the particles, deterministic. Convergence counts
// compression only, as in the papers: expansion at the free surface is not an error.
double mean_compression(const FluidParticles &p, const std::vector<float> &residual);

}  // namespace hydrolink::sph

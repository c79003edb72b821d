// Divergence-free SPH: Bender & Koschier (2015), "Divergence-free smoothed particle
// hydrodynamics", SCA '15 (simulation loop and the two solvers: Algorithms 1-3), and (2017)
// "Divergence-Free SPH for Incompressible and Viscous Fluids", IEEE TVCG 23(3).
//   factor    alpha_i = 1 / (|sum_j m_j grad W_ij + rho0_i sum_b V_b grad W_ib|^2
//                           + sum_j |m_j grad W_ij|^2)
//             (the papers' alpha_i without its rho_i, which cancels because the stiffness is
//             kept as p / rho^2)
//   divergence solve: beta_i += w Drho_i/Dt alpha_i / dt until the mean compression rate
//             times dt is below max_divergence_error
//   density solve:    beta_i += w (rho*_i - rho0_i) alpha_i / dt^2 with the predicted density
//             rho*_i = rho_i + dt Drho_i/Dt, until the mean compression is below
//             max_density_error
// with relaxation w = 0.5 and beta_i kept >= 0 (see dfsph.cpp). Both solves start from the
// previous step's stiffness (the papers' warm start). As in the authors' SPlisHSPlasH, a
// particle with fewer than 20 neighbours (free surface) takes no part in the divergence solve:
// its kernel sum is incomplete, and it would otherwise be pulled into the fluid. The physical
// pressure is p = (beta_density + beta_divergence) rho^2.
#pragma once

#include "hydrolink/sph/solvers/pressure_solver.hpp"

namespace hydrolink::sph {

class Dfsph final : public PressureSolver {
 public:
  void correct_divergence(StepContext &ctx) override;
  void correct_density(StepContext &ctx) override;

 private:
  void compute_factor(StepContext &ctx);
};

}  // namespace hydrolink::sph

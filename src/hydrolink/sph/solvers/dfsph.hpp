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
// with the relaxed, projected Jacobi iterations of jacobi.hpp, or for the density solve its
// conjugate gradient (<density_method>cg; worlds whose particles have more than one mass keep
// Jacobi). Both solves start from the previous step's whole stiffness (the papers' warm
// start). As in the authors' SPlisHSPlasH, a particle with fewer than 20 neighbours (free
// surface) takes no part in the divergence solve: its kernel sum is incomplete, and it would
// otherwise be pulled into the fluid. The physical pressure is
// p = (beta_density + beta_divergence) rho^2.
#pragma once

#include "hydrolink/sph/solvers/jacobi.hpp"

namespace hydrolink::sph {

std::vector<std::string_view> density_method_names();

class Dfsph final : public JacobiSolver {
 public:
  static constexpr std::string_view kName = "dfsph";
  static constexpr std::string_view kDoc =
      "Divergence-free SPH (Bender & Koschier 2015): a divergence solve and a density solve per "
      "step.";
  static constexpr Parameter kMaxDivergenceError{
      "max_divergence_error", "%", 0.1, kPositive,
      "Divergence solve tolerance: average compression rate over all particles, per time step."};
  static constexpr Parameter kDensityMethod{
      "density_method",
      "",
      0,
      {},
      "How the density solve iterates: `jacobi` (relaxed Jacobi), or `cg` (conjugate gradient "
      "on the particles with pressure; fewer iterations, and a still tank moves less: "
      "docs/reliability.md). `cg` needs one particle mass: worlds with several keep `jacobi`.",
      Parameter::Kind::choice,
      &density_method_names};
  static constexpr Parameter kTable[] = {kMaxDensityError, kMaxDivergenceError, kMaxIterations,
                                         kDensityMethod};

  Dfsph(const FluidModel &model, const FluidParticles &particles);
  std::string_view name() const override { return kName; }

 private:
  void correct_divergence(StepContext &ctx) override;
  void correct_density(StepContext &ctx) override;

  float max_density_error_, max_divergence_error_;  // fractions
  bool conjugate_gradient_;                         // <density_method>cg
};

}  // namespace hydrolink::sph

// Physical viscosity: the SPH Laplacian of Morris, Fox & Zhu (1997), "Modeling low Reynolds
// number incompressible flows using SPH", J. Comput. Phys. 136, in the form with the
// dimension factor 2 (d + 2) given by Monaghan (2005), "Smoothed particle hydrodynamics",
// Rep. Prog. Phys. 68, and used by Ihmsen et al. (2014, Eurographics STAR "SPH Fluids in
// Computer Graphics"):
//   a_i = 2 (d + 2) sum_j nu_ij (m_j / rho_ij) (v_ij . x_ij) / (|x_ij|^2 + 0.01 h^2) grad W_ij
// with nu_ij and rho_ij the pair means, which makes the pair forces equal and opposite. Walls
// enter with their boundary particles (v_b = 0 for static ones, mass rho0_i V_b), so the
// viscous wall stress is no-slip in the SPH sense.
#pragma once

#include "hydrolink/sph/step_context.hpp"

namespace hydrolink::sph {

inline constexpr float kMorrisDimensionFactor = 2.0f * (3 + 2);

// eps = 0.01 h^2 keeps the term finite for coincident particles.
inline float morris_epsilon(const FluidModel &model) {
  return 0.01f * model.support() * model.support();
}

// One pair's term without the dimension factor: nu/rho (v_ij . x_ij) / (|x_ij|^2 + eps) times
// the pair's weighted kernel gradient factor (m_j or V_b folded in) times x_ij.
inline Vec3f morris_term(float nu_over_rho, const Vec3f &dv, const Vec3f &r, float eps,
                         float grad_factor) {
  return (nu_over_rho * dv.dot(r) / (r.squaredNorm() + eps) * grad_factor) * r;
}

// nu_i / rho_i of the wall term: the boundary particle stands in for fluid of mass rho0_i V_b.
inline float wall_viscosity(const FluidParticles &p, std::size_t i) {
  return p.viscosity[i] * p.rest_density[i] / p.density[i];
}

// Adds the viscous acceleration to particles.a, and keeps the velocities it saw in
// work.viscosity_velocity (cleared when no particle is viscous) for the wall reactions.
void add_viscosity(StepContext &ctx);

}  // namespace hydrolink::sph

// The SPH Laplacian of velocity both viscosity methods use (viscosity.hpp): Morris, Fox & Zhu
// (1997) with Monaghan's (2005) dimension factor 2 (d + 2). A pair (i, j) at x_ij = x_i - x_j,
// v_ij = v_i - v_j adds to a_i
//   2 (d + 2) (nu/rho)_ij (v_ij . x_ij) / (|x_ij|^2 + 0.01 h^2) m_j grad W_ij,
// and m_j grad W_ij = grad_factor x_ij (neighbors.hpp), so the term is c_ij (v_ij . x_ij) x_ij
// with c_ij <= 0: linear in the velocities, which is what lets Weiler et al. solve it implicitly.
#pragma once

#include "hydrolink/sph/particles.hpp"

#include <vector>

namespace hydrolink::sph {

inline constexpr float kDimensionFactor = 2.0f * (3 + 2);

// One pair's term without the dimension factor.
inline Vec3f morris_term(float nu_over_rho, const Vec3f &dv, const Vec3f &r, float eps,
                         float grad_factor) {
  return (nu_over_rho * dv.dot(r) / (r.squaredNorm() + eps) * grad_factor) * r;
}

// c_ij of the term with the dimension factor: a_i += c_ij (v_ij . x_ij) x_ij.
inline float morris_coefficient(float nu_over_rho, const Vec3f &r, float eps, float grad_factor) {
  return kDimensionFactor * nu_over_rho * grad_factor / (r.squaredNorm() + eps);
}

// (nu / rho)_ij of a fluid pair: the pair means, which make the pair forces equal and opposite.
inline float pair_viscosity(const FluidParticles &p, std::size_t i, std::size_t j) {
  return (0.5f * (p.viscosity[i] + p.viscosity[j])) / (0.5f * (p.density[i] + p.density[j]));
}

// nu_i / rho_i of the wall term: the boundary particle stands in for fluid of mass rho0_i V_b
// and viscosity wall_nu[phase], the fluid's <boundary_viscosity> times the <wall_friction>
// scale.
inline float wall_viscosity(const FluidParticles &p, std::size_t i,
                            const std::vector<float> &wall_nu) {
  return wall_nu[p.phase[i]] * p.rest_density[i] / p.density[i];
}

}  // namespace hydrolink::sph

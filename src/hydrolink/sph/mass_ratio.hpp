// Fluids of different density in one simulation: the number-density formulation of
// Solenthaler & Pajarola 2008, "Density Contrast SPH Interfaces" (SCA), eqs. (3)-(6). A
// particle's density is its own mass times the number density delta_i = sum_j W_ij, so a light
// particle among heavy ones reads its own fluid's density instead of a mixture's:
//   rho_i      = m_i (W(0) + sum_j W_ij) + rho0_i sum_b V_b W_ib
//   Drho_i/Dt  = m_i sum_j (v_i - v_j) . grad W_ij + rho0_i sum_b V_b (v_i - v_b) . grad W_ib
//   a_i        = -1/m_i sum_j (m_i^2 k_i + m_j^2 k_j) grad W_ij - rho0_i k_i sum_b V_b grad W_ib
// with k_i = p_i / rho_i^2 the stiffness (so m_i^2 k_i = p_i / delta_i^2), and the boundary
// terms of Akinci et al. 2012 as before. The pressure pair force stays antisymmetric, so
// momentum between fluids is conserved exactly.
//
// The pair lists fold m_j into every fluid pair (FluidPair), so each equation above is that
// pair term times a power of r_ij = m_i / m_j. Where all particles have one mass, r_ij = 1
// exactly and these are the usual mass-density sums, bit for bit; EqualMasses then spares the
// per-pair lookup of m_j.
#pragma once

#include "hydrolink/sph/step_context.hpp"

#include <algorithm>
#include <cstdint>

namespace hydrolink::sph {

struct EqualMasses {
  float operator()(std::int64_t, std::uint32_t) const { return 1.0f; }
};

struct MassRatios {
  const float *mass;
  float operator()(std::int64_t i, std::uint32_t j) const { return mass[i] / mass[j]; }
};

inline bool all_equal(const std::vector<float> &mass) {
  return std::adjacent_find(mass.begin(), mass.end(), std::not_equal_to<>()) == mass.end();
}

// Calls f with the ratio r_ij that the step's particles need.
template <class F>
decltype(auto) with_mass_ratios(const StepContext &ctx, F &&f) {
  if (ctx.equal_masses) return f(EqualMasses{});
  return f(MassRatios{ctx.particles.mass.data()});
}

}  // namespace hydrolink::sph

// Density stage: rho_i = m_i (W(0) + sum_j W_ij) + rho0_i sum_b V_b W_ib (the number density of
// mass_ratio.hpp, with the boundary term of Akinci et al. 2012, eq. (6)), and the per-particle
// boundary sums sum_b V_b grad W_ib and sum_b V_b v_b . grad W_ib that the pressure solvers
// reuse in every iteration (boundaries do not move within a step).
#pragma once

#include "hydrolink/sph/step_context.hpp"

namespace hydrolink::sph {

void compute_density(StepContext &ctx);

}  // namespace hydrolink::sph

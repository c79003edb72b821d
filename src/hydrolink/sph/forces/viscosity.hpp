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

// Adds the viscous acceleration to particles.a.
void add_viscosity(StepContext &ctx);

}  // namespace hydrolink::sph

// XSPH velocity smoothing (Monaghan 1989, "On the problem of penetration in particle methods",
// J. Comput. Phys. 82, eq. (2.4); Schechter & Bridson 2012, eq. (9)):
//   v_i += c sum_j (2 m_j / (rho_i + rho_j)) (v_j - v_i) W_ij
// Symmetric weights keep momentum. Only between fluid particles: walls stay free-slip under it.
#pragma once

#include "hydrolink/sph/step_context.hpp"

namespace hydrolink::sph {

void apply_xsph(StepContext &ctx);

}  // namespace hydrolink::sph

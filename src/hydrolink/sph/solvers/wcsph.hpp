// Weakly compressible SPH: Becker & Teschner (2007), "Weakly compressible SPH for free surface
// flows", SCA. Tait equation of state (eq. 7)
//   p_i = B ((rho_i / rho0)^gamma - 1),  B = rho0 c^2 / gamma,  gamma = 7,
// clamped at zero: a negative pressure at the free surface, where the kernel sum is short of
// neighbours, would pull particles together (tensile instability). The speed of sound c keeps
// density variations near (v / c)^2; the time step obeys dt <= cfl * 2r / c.
#pragma once

#include "hydrolink/sph/solvers/pressure_solver.hpp"

namespace hydrolink::sph {

class Wcsph final : public PressureSolver {
 public:
  float max_time_step(const FluidModel &model) const override;
  void correct_density(StepContext &ctx) override;
};

}  // namespace hydrolink::sph

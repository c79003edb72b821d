// Implicit incompressible SPH: Ihmsen, Cornelis, Solenthaler, Horvath & Teschner (2014),
// "Implicit Incompressible SPH", IEEE TVCG 20(3). One solve per step of the pressure Poisson
// equation the paper derives from the continuity equation with the predicted (advected)
// density rho_adv_i = rho_i + dt sum_j m_j (v*_i - v*_j) . grad W_ij (+ the boundary term):
//   sum_j a_ij p_j = rho0 - rho_adv_i,
// by relaxed Jacobi (w = 0.5) from the last step's pressure (the paper starts from half of it;
// iisph.cpp says why not), until the mean compression is below max_density_error and at least
// two iterations ran. The diagonal
// a_ii = sum_j m_j (d_ii - d_ji) . grad W_ij + sum_b psi_b d_ii . grad W_ib, with the paper's
// displacement factors d_ii, d_ji and Akinci's boundary (psi_b = rho0 V_b, boundary pressure
// mirrored from p_i), is, in stiffness form beta = p / rho^2,
//   a_ii = -dt^2 (|sum_j m_j grad W_ij + rho0_i sum_b V_b grad W_ib|^2
//                 + m_i sum_j m_j |grad W_ij|^2).
// The off-diagonal sum is evaluated matrix-free: each iteration applies the pressure change to
// the velocities and measures the residual from them (jacobi.hpp), which is the paper's
// two-loop form. There is no divergence solve. (DFSPH's density solve differs in its diagonal:
// m_j^2 where IISPH has m_i m_j.)
#pragma once

#include "hydrolink/sph/solvers/jacobi.hpp"

namespace hydrolink::sph {

class Iisph final : public JacobiSolver {
 public:
  static constexpr std::string_view kName = "iisph";
  static constexpr std::string_view kDoc =
      "Implicit incompressible SPH (Ihmsen et al. 2014): one pressure Poisson solve per step by "
      "relaxed Jacobi.";
  static constexpr Parameter kTable[] = {kMaxDensityError, kMaxIterations};

  Iisph(const FluidModel &model, const FluidParticles &particles);
  std::string_view name() const override { return kName; }

 private:
  void correct_density(StepContext &ctx) override;

  float max_density_error_;  // fraction
};

}  // namespace hydrolink::sph

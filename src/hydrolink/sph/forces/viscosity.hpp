// Physical viscosity: the SPH Laplacian of Morris, Fox & Zhu (1997), "Modeling low Reynolds
// number incompressible flows using SPH", J. Comput. Phys. 136, in the form with the
// dimension factor 2 (d + 2) given by Monaghan (2005), "Smoothed particle hydrodynamics",
// Rep. Prog. Phys. 68, and used by Ihmsen et al. (2014, Eurographics STAR "SPH Fluids in
// Computer Graphics"):
//   a_i = 2 (d + 2) sum_j nu_ij (m_j / rho_ij) (v_ij . x_ij) / (|x_ij|^2 + 0.01 h^2) grad W_ij
// with nu_ij and rho_ij the pair means, which makes the pair forces equal and opposite. Walls
// enter with their boundary particles (v_b = 0 for static ones, mass rho0_i V_b), so the
// viscous wall stress is no-slip in the SPH sense. The kinematic viscosity nu_i is each
// fluid's <viscosity> (its material), so the force has no parameter of its own.
#pragma once

#include "hydrolink/sph/forces/force.hpp"

namespace hydrolink::sph {

class Viscosity final : public Force {
 public:
  static constexpr std::string_view kName = "viscosity";
  static constexpr std::string_view kDoc =
      "Morris et al. (1997) viscosity with each fluid's `<viscosity>`; on when a fluid has one.";
  static constexpr ParameterTable kTable{};

  static std::unique_ptr<Force> make(const FluidModel &model, const FluidParticles &particles);
  explicit Viscosity(const FluidModel &model);
  std::string_view name() const override { return kName; }
  void apply(StepContext &ctx) override;
  // The viscous wall term m_i dt a_ib, with the velocities the force saw.
  void add_boundary_reaction(const StepContext &ctx,
                             std::vector<BoundaryImpulse> &impulses) const override;

 private:
  float epsilon_;  // 0.01 h^2 keeps the term finite for coincident particles
  std::vector<Vec3f> seen_velocity_;  // the velocities of this step's apply
};

}  // namespace hydrolink::sph

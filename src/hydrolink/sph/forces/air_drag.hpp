// Drag of the surrounding air on the fluid (Gissler et al. 2017, "Approximate Air-Fluid
// Interactions for SPH", VRIPHYS), on when the world has an <air> (sph/air.hpp). Each particle
// is a drop of its own mass, radius L = (3 m / (4 pi rho0))^(1/3), in air of density rho_a,
// kinematic viscosity nu_a and velocity v_a; with u = v_a - v_i the air's velocity relative
// to it:
//   F_i = 1/2 rho_a C_D A |u| u                                                   (eq. 2)
//   Re = 2 L |u| / nu_a;  C_sphere = 24 / Re (1 + Re^(2/3) / 6) for Re <= 1000, else 0.424
//   C_D,drop = C_sphere (1 + 2.632 y),  A_drop = pi (L + C_b L y)^2               (eqs. 9, 12)
// The drop's deformation y is the Taylor analogy breakup (O'Rourke & Amsden 1987) peak under
// a suddenly applied wind:
//   y = min(1, C_F We c_def / (C_k C_b)),  We = rho_a |u|^2 L / sigma             (eq. 8)
//   c_def = 1 + exp(-pi / (omega t_d)),  1/t_d = C_d nu / (2 L^2),
//   omega^2 = C_k sigma / (rho0 L^3) - 1/t_d^2
// with C_F = 1/3, C_k = 8, C_d = 5, C_b = 1/2. c_def is the step response's first maximum, at
// t = pi / omega (the paper's eqs. 6-7 locate the same maximum); an overdamped drop
// (omega^2 <= 0) creeps to the static deflection, c_def = 1. A fluid without
// <surface_tension> keeps round drops (y = 0). Inside the fluid, with N_i neighbours and
// f = min(1, N_i / (2/3 N_full)) (N_full: the neighbours of a particle in the full lattice):
//   C_D = (1 - f) C_D,drop + f,  A = w_i ((1 - f) A_drop + f V_i^(2/3))           (eqs. 10-14)
//   w_i = clamp(1 - max_j u^ . (x_i - x_j)^, 0, 1)                                (eq. 15)
// so a particle shielded by a neighbour upwind feels none.
//
// The force is external (the air is not simulated): it changes the fluid's momentum by what
// StepStats::air_impulse reports and has no reaction on bodies. It is integrated implicitly in
// the relative speed, u_new = u / (1 + dt k |u|) with k = F_i / (m_i |u|^2) taken at the
// predicted velocity, so it never reverses the relative velocity however small the drop.
#pragma once

#include "hydrolink/sph/forces/force.hpp"

namespace hydrolink::sph {

class AirDrag final : public Force {
 public:
  static constexpr std::string_view kName = "air_drag";
  static constexpr std::string_view kDoc =
      "Drag of the `<air>` on the fluid (Gissler et al. 2017); on when the world has an `<air>`.";
  static constexpr ParameterTable kTable{};

  static std::unique_ptr<Force> make(const FluidModel &model);
  explicit AirDrag(const FluidModel &model);
  std::string_view name() const override { return kName; }
  std::string describe() const override;
  void apply(StepContext &) override {}
  void correct_velocity(StepContext &ctx) override;

  // k = F / (m |u|^2) of particle i (1/m) for the relative air velocity u = direction * speed.
  float drag_factor(const StepContext &ctx, std::size_t i, const Vec3f &direction,
                    float speed) const;

 private:
  AirModel air_;
  std::vector<FluidModel::Material> materials_;  // per fluid
  float full_neighbours_;                        // N_full
  std::vector<Vec3f> velocity_change_;
};

}  // namespace hydrolink::sph

// Weakly compressible SPH: Becker & Teschner (2007), "Weakly compressible SPH for free surface
// flows", SCA. Tait equation of state (eq. 7)
//   p_i = B ((rho_i / rho0)^gamma - 1),  B = rho0 c^2 / gamma,
// clamped at zero: a negative pressure at the free surface, where the kernel sum is short of
// neighbours, would pull particles together (tensile instability). The speed of sound c keeps
// density variations near (v / c)^2; the time step obeys dt <= cfl * 2r / c.
#pragma once

#include "hydrolink/sph/solvers/pressure_solver.hpp"

namespace hydrolink::sph {

class Wcsph final : public PressureSolver {
 public:
  static constexpr std::string_view kName = "wcsph";
  static constexpr std::string_view kDoc =
      "Weakly compressible SPH (Becker & Teschner 2007): pressure from the Tait equation, no "
      "solve; small time steps.";
  static constexpr Parameter kSpeedOfSound{
      "speed_of_sound", "m/s", 0, kNonNegative,
      "Speed of sound c. 0 picks it from the fluid: 10 x the free-fall speed over its height, "
      "sqrt(2 |g| h)."};
  static constexpr Parameter kTaitExponent{
      "tait_exponent", "", 7, {1, kInf, false, false},
      "Exponent gamma of the Tait equation (7 for water, Becker & Teschner 2007)."};
  static constexpr Parameter kTable[] = {kSpeedOfSound, kTaitExponent};

  // Throws InputError when no time step fits the speed of sound (or none can be picked).
  Wcsph(const FluidModel &model, const FluidParticles &particles);
  std::string_view name() const override { return kName; }
  float max_time_step() const override { return max_time_step_; }
  std::string describe() const override;

 private:
  void correct_density(StepContext &ctx) override;

  bool automatic_;
  float speed_of_sound_, tait_exponent_, max_time_step_;
  std::vector<float> stiffness_, residual_;
};

}  // namespace hydrolink::sph

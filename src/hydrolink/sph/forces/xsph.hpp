// XSPH velocity smoothing (Monaghan 1989, "On the problem of penetration in particle methods",
// J. Comput. Phys. 82, eq. (2.4); Schechter & Bridson 2012, eq. (9)):
//   v_i += c sum_j (2 m_j / (rho_i + rho_j)) (v_j - v_i) W_ij
// Symmetric weights keep momentum. Only between fluid particles: walls stay free-slip under it,
// and it has no boundary reaction.
#pragma once

#include "hydrolink/sph/forces/force.hpp"

namespace hydrolink::sph {

class Xsph final : public Force {
 public:
  static constexpr std::string_view kName = "xsph";
  static constexpr std::string_view kDoc = "XSPH velocity smoothing (Monaghan 1989).";
  static constexpr Parameter kCoefficient{
      "xsph", "", 0.05, {0, 1, false, false},
      "XSPH velocity smoothing coefficient c. 0 turns it off."};
  static constexpr Parameter kTable[] = {kCoefficient};

  static std::unique_ptr<Force> make(const FluidModel &model);
  explicit Xsph(float coefficient) : coefficient_(coefficient) {}
  std::string_view name() const override { return kName; }
  void apply(StepContext &ctx) override;

 private:
  float coefficient_;
  std::vector<Vec3f> velocity_change_;
};

}  // namespace hydrolink::sph

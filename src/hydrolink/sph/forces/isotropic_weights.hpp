// Pair weights that make the viscosity's Laplacian (morris_laplacian.hpp) isotropic on each
// particle's own neighbourhood.
//
// For a strain rate E the projected Morris term carries the stress T_i : E, with T_i the fourth
// moment sum_j c_j x_ij x_ij x_ij x_ij of the neighbourhood (c_j the pair's coefficient without
// its viscosity). The continuum's T is isotropic, and the dimension factor makes it exact. On the
// cubic lattice that fluid starts on, and that layered shear keeps, T has an l = 4 (cubic
// harmonic) part: lattice-aligned shear is carried at 0.70 of nu, shear at 45 degrees to the
// axes at 1.44, and plane Couette comes out 28 % short (docs/validation.md, "Viscosity").
//
// Each pair's coefficient is weighed by (w_i(e) + w_j(e)) / 2, a wall pair's by w_i(e), with
// e = x_ij / |x_ij| and
//   w_i(e) = s_i (1 + lambda h_i(e) / S_i),   s_i = S_i^2 / (S_i^2 + lambda T_i : H_i),
// h_i(e) = e e e e : H_i, H_i the harmonic (fully traceless) part of T_i, S_i = T_i,aabb its
// trace, which s_i keeps. lambda < 0 is the value that makes the rest lattice's response
// isotropic,
//   lambda = -S (T : H) / sum_j c_j |x_j|^4 h(e_j)^2   summed over the rest lattice,
// exact there because its anisotropy has the one direction H; a rotated lattice is corrected as
// well, and a jittered one mostly (docs/viscosity_lattice_isotropy.py). The force stays along
// x_ij and symmetric, so momentum and angular momentum stay exact and the implicit solve's matrix
// stays symmetric; weights are held >= 0, so every pair still dissipates. A planar free surface
// or wall adds no l = 4 part (T is even in e): only the arrangement's anisotropy is corrected.
#pragma once

#include "hydrolink/sph/model.hpp"
#include "hydrolink/sph/step_context.hpp"

#include <algorithm>
#include <array>
#include <vector>

namespace hydrolink::sph {

struct MonomialExponents {
  int x, y, z;
};
// The degree-four monomials x^a y^b z^c, a + b + c = 4, in the order a quartic's fifteen
// coefficients are kept.
constexpr std::array<MonomialExponents, 15> kQuarticExponents = {{{4, 0, 0},
                                                                  {3, 1, 0},
                                                                  {3, 0, 1},
                                                                  {2, 2, 0},
                                                                  {2, 1, 1},
                                                                  {2, 0, 2},
                                                                  {1, 3, 0},
                                                                  {1, 2, 1},
                                                                  {1, 1, 2},
                                                                  {1, 0, 3},
                                                                  {0, 4, 0},
                                                                  {0, 3, 1},
                                                                  {0, 2, 2},
                                                                  {0, 1, 3},
                                                                  {0, 0, 4}}};

using Quartic = std::array<float, 15>;

// The monomials of x (anything with x[0], x[1], x[2]) in that order.
template <class T, class V>
inline std::array<T, 15> quartic_monomials(const V &x) {
  T power[3][5];
  for (int a = 0; a < 3; ++a) {
    power[a][0] = T(1);
    for (int k = 1; k < 5; ++k) power[a][k] = power[a][k - 1] * static_cast<T>(x[a]);
  }
  std::array<T, 15> out;
  for (int m = 0; m < 15; ++m) {
    const MonomialExponents e = kQuarticExponents[m];
    out[m] = power[0][e.x] * power[1][e.y] * power[2][e.z];
  }
  return out;
}

class IsotropicWeights {
 public:
  explicit IsotropicWeights(const FluidModel &model);

  // Each particle's w_i from its fluid and wall pairs at this step's positions.
  void compute(const StepContext &ctx);

  // The weight of the pair (i, j) at x_ij = r, and of a wall pair of i at r.
  float pair(std::size_t i, std::size_t j, const Vec3f &r) const {
    const Quartic e = directions(r);
    return 0.5f * (weight(i, e) + weight(j, e));
  }
  float wall(std::size_t i, const Vec3f &r) const { return weight(i, directions(r)); }

  float lambda() const { return lambda_; }

 private:
  struct Coefficients {  // w_i(e) = constant + sum_m quartic[m] e^m
    float constant = 1.0f;
    Quartic quartic{};
  };
  static Quartic directions(const Vec3f &r) {  // the monomials of r / |r|
    const float r2 = r.squaredNorm();
    Quartic e = quartic_monomials<float>(r);
    const float scale = r2 > 0.0f ? 1.0f / (r2 * r2) : 0.0f;
    for (float &v : e) v *= scale;
    return e;
  }
  float weight(std::size_t i, const Quartic &e) const {
    const Coefficients &c = coefficients_[i];
    float w = c.constant;
    for (int m = 0; m < 15; ++m) w += c.quartic[m] * e[m];
    return std::max(w, 0.0f);
  }
  // w_i from the moments M_m = sum_j c_j x^m of a neighbourhood.
  Coefficients from_moments(const Quartic &moments) const;

  float epsilon_;  // 0.01 h^2, as the Laplacian's
  float lambda_;
  std::vector<Coefficients> coefficients_;
};

// Calls f with the pair weights the viscosity uses: the isotropic ones, or 1 for every pair.
struct PlainWeights {
  float pair(std::size_t, std::size_t, const Vec3f &) const { return 1.0f; }
  float wall(std::size_t, const Vec3f &) const { return 1.0f; }
};
template <class F>
decltype(auto) with_pair_weights(const IsotropicWeights *weights, F &&f) {
  if (weights) return f(*weights);
  return f(PlainWeights{});
}

}  // namespace hydrolink::sph

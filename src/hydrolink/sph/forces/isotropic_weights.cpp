#include "hydrolink/sph/forces/isotropic_weights.hpp"

#include "hydrolink/sph/forces/morris_laplacian.hpp"

#include <algorithm>
#include <cmath>
#include <variant>

namespace hydrolink::sph {
namespace {

constexpr int index_of(MonomialExponents e) {
  for (int m = 0; m < 15; ++m)
    if (kQuarticExponents[m].x == e.x && kQuarticExponents[m].y == e.y &&
        kQuarticExponents[m].z == e.z)
      return m;
  return -1;
}

// The exponents of x_a x_b x_k x_k.
constexpr MonomialExponents product(int a, int b, int k) {
  MonomialExponents e{0, 0, 0};
  for (const int axis : {a, b, k, k}) (axis == 0 ? e.x : axis == 1 ? e.y : e.z) += 1;
  return e;
}

// kProductIndex[a][b][k]: the monomial of x_a x_b x_k x_k.
constexpr auto kProductIndex = [] {
  std::array<std::array<std::array<int, 3>, 3>, 3> table{};
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b)
      for (int k = 0; k < 3; ++k) table[a][b][k] = index_of(product(a, b, k));
  return table;
}();

// 4! / (a! b! c!): how many of T's 81 entries hold the moment of monomial m.
constexpr double multiplicity(MonomialExponents e) {
  constexpr int factorial[] = {1, 1, 2, 6, 24};
  return 24.0 / (factorial[e.x] * factorial[e.y] * factorial[e.z]);
}

// From the moments M_m = T's entries: the trace S = T_aabb, the coefficients of
// h(e) = e e e e : T - 6/7 e . T_aacc . e + 3/35 S, which is e e e e : H on the unit sphere (the
// harmonic decomposition of a quartic), and T : H = sum_m M_m h_m.
template <class T>
struct Harmonic {
  T trace = 0, contraction = 0;
  std::array<T, 15> h{};
};
template <class T>
Harmonic<T> harmonic_part(const std::array<T, 15> &moment) {
  Harmonic<T> out;
  T t2[3][3] = {};
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b)
      for (int k = 0; k < 3; ++k) t2[a][b] += moment[kProductIndex[a][b][k]];
  out.trace = t2[0][0] + t2[1][1] + t2[2][2];
  for (int m = 0; m < 15; ++m)
    out.h[m] = static_cast<T>(multiplicity(kQuarticExponents[m])) * moment[m];
  // On the unit sphere e . t2 . e = e . t2 . e |e|^2 and 1 = |e|^4: written as quartics.
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b)
      for (int k = 0; k < 3; ++k) {
        out.h[kProductIndex[a][b][k]] -= T(6) / T(7) * t2[a][b];
        if (a == b) out.h[kProductIndex[a][a][k]] += T(3) / T(35) * out.trace;
      }
  for (int m = 0; m < 15; ++m) out.contraction += moment[m] * out.h[m];
  return out;
}

// c_j of the moments for a pair at x with V_j grad_factor_j = volume_grad: the Laplacian's own
// coefficient without its viscosity, sign turned so that c_j > 0 (the weights do not depend on
// the moments' positive scale).
float moment_coefficient(float volume_grad, const Vec3f &x, float epsilon) {
  return -morris_coefficient(1.0f, x, epsilon, volume_grad);
}

// lambda over the rest lattice (spacing 2r; the support, 4r, reaches two spacings).
float rest_lattice_lambda(const FluidModel &model, float epsilon) {
  const double spacing = model.diameter();
  std::vector<std::pair<Eigen::Vector3d, double>> neighbours;  // x_j, c_j
  std::array<double, 15> moment{};
  std::visit(
      [&](const auto &kernel) {
        for (int i = -2; i <= 2; ++i)
          for (int j = -2; j <= 2; ++j)
            for (int k = -2; k <= 2; ++k) {
              const Eigen::Vector3d x = spacing * Eigen::Vector3d(i, j, k);
              const double r = x.norm();
              if (r == 0.0 || r >= kernel.support()) continue;
              const double c = moment_coefficient(static_cast<float>(std::pow(spacing, 3)) *
                                                      kernel.gradient_factor(static_cast<float>(r)),
                                                  x.cast<float>(), epsilon);
              neighbours.emplace_back(x, c);
              const auto xm = quartic_monomials<double>(x);
              for (int m = 0; m < 15; ++m) moment[m] += c * xm[m];
            }
      },
      model.kernel);
  const Harmonic<double> part = harmonic_part(moment);
  double curvature = 0.0;  // sum_j c_j |x_j|^4 h(e_j)^2
  for (const auto &[x, c] : neighbours) {
    const auto xm = quartic_monomials<double>(x);
    double h = 0.0;
    for (int m = 0; m < 15; ++m) h += part.h[m] * xm[m];
    curvature += c * h * h / std::pow(x.squaredNorm(), 2);
  }
  // A kernel whose lattice were isotropic already would need no correction.
  return curvature > 0.0 ? static_cast<float>(-part.trace * part.contraction / curvature) : 0.0f;
}

}  // namespace

IsotropicWeights::IsotropicWeights(const FluidModel &model)
    : epsilon_(0.01f * model.support() * model.support()),
      lambda_(rest_lattice_lambda(model, epsilon_)) {}

IsotropicWeights::Coefficients IsotropicWeights::from_moments(const Quartic &moment) const {
  const Harmonic<float> part = harmonic_part(moment);
  const float s2 = part.trace * part.trace;
  Coefficients out;
  if (!(part.trace > 0.0f) || !(part.contraction > 0.0f)) return out;
  // A neighbourhood far more anisotropic than the lattice (whose lambda T:H is 0.17 S^2) gets
  // a partial correction: the trace's scale stays at most 2.
  const float lambda = std::max(lambda_, -0.5f * s2 / part.contraction);
  out.constant = s2 / (s2 + lambda * part.contraction);
  for (int m = 0; m < 15; ++m) out.quartic[m] = out.constant * lambda / part.trace * part.h[m];
  return out;
}

void IsotropicWeights::compute(const StepContext &ctx) {
  const FluidParticles &p = ctx.particles;
  const auto n = static_cast<std::int64_t>(p.size());
  const float eps = epsilon_;
  coefficients_.resize(n);
#pragma omp parallel for schedule(static)
  for (std::int64_t i = 0; i < n; ++i) {
    Quartic moment{};
    const auto add = [&](const Vec3f &x, float c) {
      const Quartic xm = quartic_monomials<float>(x);
      for (int m = 0; m < 15; ++m) moment[m] += c * xm[m];
    };
    for (const FluidPair &q : ctx.neighbors.fluid.of(i)) {
      const Vec3f x = p.x[i] - p.x[q.j];
      add(x, moment_coefficient(q.mass_grad_factor / p.density[q.j], x, eps));
    }
    for (const BoundaryPair &q : ctx.neighbors.boundary.of(i)) {
      const Vec3f x = p.x[i] - ctx.boundary.x[q.b];
      add(x, moment_coefficient(q.volume_grad_factor, x, eps));
    }
    coefficients_[i] = from_moments(moment);
  }
}

}  // namespace hydrolink::sph

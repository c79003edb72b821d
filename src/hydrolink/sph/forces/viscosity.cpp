#include "hydrolink/sph/forces/viscosity.hpp"

#include <algorithm>

namespace hydrolink::sph {
namespace {

constexpr float kDimensionFactor = 2.0f * (3 + 2);

// One pair's term without the dimension factor: nu/rho (v_ij . x_ij) / (|x_ij|^2 + eps) times
// the pair's weighted kernel gradient factor (m_j or V_b folded in) times x_ij.
inline Vec3f morris_term(float nu_over_rho, const Vec3f &dv, const Vec3f &r, float eps,
                         float grad_factor) {
  return (nu_over_rho * dv.dot(r) / (r.squaredNorm() + eps) * grad_factor) * r;
}

// nu_i / rho_i of the wall term: the boundary particle stands in for fluid of mass rho0_i V_b.
inline float wall_viscosity(const FluidParticles &p, std::size_t i) {
  return p.viscosity[i] * p.rest_density[i] / p.density[i];
}

}  // namespace

std::unique_ptr<Force> Viscosity::make(const FluidModel &model, const FluidParticles &p) {
  if (std::all_of(p.viscosity.begin(), p.viscosity.end(), [](float nu) { return nu == 0.0f; }))
    return nullptr;
  return std::make_unique<Viscosity>(model);
}

Viscosity::Viscosity(const FluidModel &model)
    : epsilon_(0.01f * model.support() * model.support()) {}

void Viscosity::apply(StepContext &ctx) {
  FluidParticles &p = ctx.particles;
  const float eps = epsilon_;
  const auto n = static_cast<std::int64_t>(p.size());
  seen_velocity_.assign(p.v.begin(), p.v.end());
#pragma omp parallel for schedule(static)
  for (std::int64_t i = 0; i < n; ++i) {
    const Vec3f xi = p.x[i], vi = p.v[i];
    Vec3f a = Vec3f::Zero();
    for (const FluidPair &q : ctx.neighbors.fluid.of(i)) {
      const float nu = 0.5f * (p.viscosity[i] + p.viscosity[q.j]);
      const float rho = 0.5f * (p.density[i] + p.density[q.j]);
      a += morris_term(nu / rho, vi - p.v[q.j], xi - p.x[q.j], eps, q.mass_grad_factor);
    }
    const float wall = wall_viscosity(p, i);
    for (const BoundaryPair &q : ctx.neighbors.boundary.of(i))
      a += morris_term(wall, vi - ctx.boundary.velocity[q.b], xi - ctx.boundary.x[q.b], eps,
                       q.volume_grad_factor);
    p.a[i] += kDimensionFactor * a;
  }
}

void Viscosity::add_boundary_reaction(const StepContext &ctx,
                                      std::vector<BoundaryImpulse> &impulses) const {
  const FluidParticles &p = ctx.particles;
  add_pair_reactions(ctx, impulses, [&](std::size_t i, const BoundaryPair &q) -> Vec3f {
    const Vec3f r = p.x[i] - ctx.boundary.x[q.b];
    const Vec3f dv = seen_velocity_[i] - ctx.boundary.velocity[q.b];
    return (p.mass[i] * ctx.dt * kDimensionFactor) *
           morris_term(wall_viscosity(p, i), dv, r, epsilon_, q.volume_grad_factor);
  });
}

}  // namespace hydrolink::sph

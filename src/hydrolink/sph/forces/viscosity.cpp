#include "hydrolink/sph/forces/viscosity.hpp"

#include <algorithm>

namespace hydrolink::sph {

void add_viscosity(StepContext &ctx) {
  FluidParticles &p = ctx.particles;
  if (std::all_of(p.viscosity.begin(), p.viscosity.end(), [](float nu) { return nu == 0.0f; }))
    return;
  const float eps = 0.01f * ctx.model.support() * ctx.model.support();
  constexpr float kDimensionFactor = 2.0f * (3 + 2);
  const auto n = static_cast<std::int64_t>(p.size());
#pragma omp parallel for schedule(static)
  for (std::int64_t i = 0; i < n; ++i) {
    const Vec3f xi = p.x[i], vi = p.v[i];
    Vec3f a = Vec3f::Zero();
    for (const FluidPair &q : ctx.neighbors.fluid.of(i)) {
      const Vec3f r = xi - p.x[q.j];
      const float nu = 0.5f * (p.viscosity[i] + p.viscosity[q.j]);
      const float rho = 0.5f * (p.density[i] + p.density[q.j]);
      a += (nu / rho * (vi - p.v[q.j]).dot(r) / (r.squaredNorm() + eps) * q.mass_grad_factor) * r;
    }
    const float wall = p.viscosity[i] * p.rest_density[i] / p.density[i];
    for (const BoundaryPair &q : ctx.neighbors.boundary.of(i)) {
      const Vec3f r = xi - ctx.boundary.x[q.b];
      a += (wall * vi.dot(r) / (r.squaredNorm() + eps) * q.volume_grad_factor) * r;
    }
    p.a[i] += kDimensionFactor * a;
  }
}

}  // namespace hydrolink::sph

#include "hydrolink/sph/forces/viscosity.hpp"

#include <algorithm>

namespace hydrolink::sph {

void add_viscosity(StepContext &ctx) {
  FluidParticles &p = ctx.particles;
  if (std::all_of(p.viscosity.begin(), p.viscosity.end(), [](float nu) { return nu == 0.0f; })) {
    ctx.work.viscosity_velocity.clear();
    return;
  }
  const float eps = morris_epsilon(ctx.model);
  const auto n = static_cast<std::int64_t>(p.size());
  ctx.work.viscosity_velocity.assign(p.v.begin(), p.v.end());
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
    p.a[i] += kMorrisDimensionFactor * a;
  }
}

}  // namespace hydrolink::sph

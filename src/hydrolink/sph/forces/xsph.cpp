#include "hydrolink/sph/forces/xsph.hpp"

namespace hydrolink::sph {

void apply_xsph(StepContext &ctx) {
  const float c = ctx.model.xsph;
  if (c == 0.0f) return;
  FluidParticles &p = ctx.particles;
  std::vector<Vec3f> &dv = ctx.work.velocity_change;
  const auto n = static_cast<std::int64_t>(p.size());
  dv.resize(n);
#pragma omp parallel for schedule(static)
  for (std::int64_t i = 0; i < n; ++i) {
    const Vec3f vi = p.v[i];
    Vec3f s = Vec3f::Zero();
    for (const FluidPair &q : ctx.neighbors.fluid.of(i))
      s += (2.0f * q.mass_kernel / (p.density[i] + p.density[q.j])) * (p.v[q.j] - vi);
    dv[i] = c * s;
  }
#pragma omp parallel for schedule(static)
  for (std::int64_t i = 0; i < n; ++i) p.v[i] += dv[i];
}

}  // namespace hydrolink::sph

#include "hydrolink/sph/forces/xsph.hpp"

namespace hydrolink::sph {

void apply_xsph(StepContext &ctx) {
  const float c = ctx.model.xsph;
  if (c == 0.0f) return;
  FluidParticles &p = ctx.particles;
  std::vector<Vec3f> &dv = ctx.work.velocity_change;
  const auto n = static_cast<std::int64_t>(p.size());
  dv.resize(n);
  std::visit(
      [&](const auto &kernel) {
#pragma omp parallel for schedule(static)
        for (std::int64_t i = 0; i < n; ++i) {
          const Vec3f xi = p.x[i], vi = p.v[i];
          Vec3f s = Vec3f::Zero();
          for (const FluidPair &q : ctx.neighbors.fluid.of(i))
            s += (2.0f * p.mass[q.j] / (p.density[i] + p.density[q.j]) *
                  kernel.value((xi - p.x[q.j]).norm())) * (p.v[q.j] - vi);
          dv[i] = c * s;
        }
      },
      ctx.model.kernel);
#pragma omp parallel for schedule(static)
  for (std::int64_t i = 0; i < n; ++i) p.v[i] += dv[i];
}

}  // namespace hydrolink::sph

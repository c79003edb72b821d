#include "hydrolink/sph/forces/xsph.hpp"

namespace hydrolink::sph {

std::unique_ptr<Force> Xsph::make(const FluidModel &model) {
  const auto c = static_cast<float>(model.parameters.number(kCoefficient));
  if (c == 0.0f) return nullptr;
  return std::make_unique<Xsph>(c);
}

void Xsph::apply(StepContext &ctx) {
  const float c = coefficient_;
  FluidParticles &p = ctx.particles;
  std::vector<Vec3f> &dv = velocity_change_;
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

#include "hydrolink/sph/solvers/wcsph.hpp"

#include <algorithm>
#include <cmath>

namespace hydrolink::sph {

float Wcsph::max_time_step(const FluidModel &model) const {
  return model.cfl * model.diameter() / model.speed_of_sound;
}

void Wcsph::correct_density(StepContext &ctx) {
  FluidParticles &p = ctx.particles;
  Workspace &w = ctx.work;
  const auto n = static_cast<std::int64_t>(p.size());
  const float c2 = ctx.model.speed_of_sound * ctx.model.speed_of_sound;
  const float gamma = ctx.model.tait_exponent;
  w.stiffness.resize(n);
  w.residual.resize(n);
#pragma omp parallel for schedule(static)
  for (std::int64_t i = 0; i < n; ++i) {
    const float rho0 = p.rest_density[i], rho = p.density[i];
    const float pressure = std::max(0.0f, rho0 * c2 / gamma * (std::pow(rho / rho0, gamma) - 1.0f));
    p.pressure[i] = pressure;
    w.stiffness[i] = pressure / (rho * rho);
    w.residual[i] = rho - rho0;
  }
  ctx.stats.density_error = mean_compression(p, w.residual);
  ctx.stats.density_iterations = 0;
  apply_stiffness(ctx, w.stiffness, ctx.dt);
}

}  // namespace hydrolink::sph

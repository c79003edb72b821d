#include "hydrolink/sph/solvers/pressure_solver.hpp"

#include "hydrolink/sph/parallel.hpp"
#include "hydrolink/sph/solvers/dfsph.hpp"
#include "hydrolink/sph/solvers/wcsph.hpp"

#include <algorithm>

namespace hydrolink::sph {

std::unique_ptr<PressureSolver> make_pressure_solver(PressureSolverKind kind) {
  switch (kind) {
    case PressureSolverKind::dfsph:
      return std::make_unique<Dfsph>();
    case PressureSolverKind::wcsph:
      return std::make_unique<Wcsph>();
  }
  return nullptr;
}

void apply_stiffness(StepContext &ctx, const std::vector<float> &beta, float dt) {
  FluidParticles &p = ctx.particles;
  const auto n = static_cast<std::int64_t>(p.size());
#pragma omp parallel for schedule(static)
  for (std::int64_t i = 0; i < n; ++i) {
    const Vec3f xi = p.x[i];
    const float bi = beta[i];
    Vec3f s = (p.rest_density[i] * bi) * ctx.work.boundary_gradient[i];
    for (const FluidPair &q : ctx.neighbors.fluid.of(i))
      s += ((bi + beta[q.j]) * q.mass_grad_factor) * (xi - p.x[q.j]);
    p.v[i] -= dt * s;
    ctx.work.pressure_impulse[i] += dt * bi;
  }
}

double mean_compression(const FluidParticles &p, const std::vector<float> &residual) {
  if (p.size() == 0) return 0.0;
  return deterministic_sum(
             p.size(),
             [&](std::size_t i) {
               return static_cast<double>(std::max(residual[i], 0.0f) / p.rest_density[i]);
             }) /
         static_cast<double>(p.size());
}

}  // namespace hydrolink::sph

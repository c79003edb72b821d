#include "hydrolink/sph/solvers/dfsph.hpp"

namespace hydrolink::sph {
namespace {

// The solver's state: the stiffness of the last step's two solves (warm starts).
enum StateArray : std::size_t { kWarmDensity, kWarmDivergence, kStateArrays };

}  // namespace

std::vector<std::string_view> density_method_names() { return {"jacobi", "cg"}; }

Dfsph::Dfsph(const FluidModel &model, const FluidParticles &)
    : JacobiSolver(kStateArrays, model),
      max_density_error_(static_cast<float>(model.parameters.number(kMaxDensityError) / 100.0)),
      max_divergence_error_(
          static_cast<float>(model.parameters.number(kMaxDivergenceError) / 100.0)),
      conjugate_gradient_(model.parameters.choice(kDensityMethod) == "cg") {}

void Dfsph::correct_divergence(StepContext &ctx) {
  compute_diagonal(ctx);  // alpha_i
  const float dt = ctx.previous_dt;
  auto residual = [&](std::int64_t i, auto ratio) {
    if (ctx.work.neighbour_count[i] < kMinNeighboursForDivergence) return 0.0f;
    return density_rate(ctx, i, ratio) * dt;  // density change over one step
  };
  const Result r = iterate(
      ctx, {state(kWarmDivergence, ctx.particles.size()), 1.0f, 1, max_divergence_error_, dt},
      residual);
  ctx.stats.divergence_iterations = r.iterations;
  ctx.stats.divergence_error = r.error;
  ctx.stats.divergence_converged = r.converged;
}

void Dfsph::correct_density(StepContext &ctx) {
  FluidParticles &p = ctx.particles;
  const float dt = ctx.dt;
  auto residual = [&](std::int64_t i, auto ratio) {
    return p.density[i] + dt * density_rate(ctx, i, ratio) - p.rest_density[i];
  };
  std::vector<float> &density = state(kWarmDensity, p.size());
  const Result r =
      iterate(ctx, {density, 1.0f, 2, max_density_error_, dt, conjugate_gradient_}, residual);
  ctx.stats.density_iterations = r.iterations;
  ctx.stats.density_error = r.error;
  ctx.stats.density_converged = r.converged;
  const std::vector<float> &divergence = state()[kWarmDivergence];
  const auto n = static_cast<std::int64_t>(p.size());
#pragma omp parallel for schedule(static)
  for (std::int64_t i = 0; i < n; ++i)
    p.pressure[i] = (density[i] + divergence[i]) * p.density[i] * p.density[i];
}

}  // namespace hydrolink::sph

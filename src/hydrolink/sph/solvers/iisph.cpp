#include "hydrolink/sph/solvers/iisph.hpp"

namespace hydrolink::sph {
namespace {

enum StateArray : std::size_t { kStiffness, kStateArrays };  // the last step's beta_i

// The paper starts each solve from 0.5 p_i(t - dt). With projected Jacobi on a deep still column
// that loses half the hydrostatic pressure every step, and relaxed Jacobi rebuilds it slowly
// (long-wavelength error decays slowest): in the hydrostatic tank (0.24 m deep, r = 5 mm) 587 of
// 600 solves stopped at 100 iterations above tolerance and the pressure 4 cm down read 6 % low.
// From the whole last pressure, as DFSPH does: 18 of 600, and 4 % (test_hydrostatic).
constexpr float kInitialPressureFraction = 1.0f;
constexpr int kMinIterations = 2;

}  // namespace

Iisph::Iisph(const FluidModel &model, const FluidParticles &)
    : JacobiSolver(kStateArrays, model),
      max_density_error_(static_cast<float>(model.parameters.number(kMaxDensityError) / 100.0)) {}

void Iisph::correct_density(StepContext &ctx) {
  FluidParticles &p = ctx.particles;
  compute_diagonal(ctx);  // -dt^2 / a_ii
  const float dt = ctx.dt;
  auto residual = [&](std::int64_t i, auto ratio) {
    return p.density[i] + dt * density_rate(ctx, i, ratio) - p.rest_density[i];
  };
  std::vector<float> &beta = state(kStiffness, p.size());
  const Result r = iterate(
      ctx, {beta, kInitialPressureFraction, kMinIterations, max_density_error_, dt}, residual);
  ctx.stats.density_iterations = r.iterations;
  ctx.stats.density_error = r.error;
  ctx.stats.density_converged = r.converged;
  const auto n = static_cast<std::int64_t>(p.size());
#pragma omp parallel for schedule(static)
  for (std::int64_t i = 0; i < n; ++i) p.pressure[i] = beta[i] * p.density[i] * p.density[i];
}

}  // namespace hydrolink::sph

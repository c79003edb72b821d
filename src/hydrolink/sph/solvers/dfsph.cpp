#include "hydrolink/sph/solvers/dfsph.hpp"

#include <algorithm>

namespace hydrolink::sph {
namespace {

// Pressure can push but not pull: the solves are projected Jacobi iterations for the
// complementarity problem rho* <= rho0, p >= 0, p (rho* - rho0) = 0. Each update uses the signed
// error and the stiffness is projected back to >= 0, so stiffness carried over from the last
// step (the warm start, taken whole) is taken back where the fluid no longer needs it. Signed
// Jacobi updates need relaxation to converge; 0.5 is the relaxed Jacobi factor of IISPH
// (Ihmsen et al. 2014, "Implicit incompressible SPH", IEEE TVCG 20(3)). (With increments clamped
// at zero instead, a whole warm start re-applies old collision impulses and the dam break blows
// up.)
constexpr float kRelaxation = 0.5f;

// Particles with fewer neighbours sit at the free surface (a full 3D neighbourhood at support
// 4 r holds about 33).
constexpr std::uint16_t kMinNeighboursForDivergence = 20;

// Drho_i/Dt = sum_j m_j (v_i - v_j) . grad W_ij + rho0_i sum_b V_b (v_i - v_b) . grad W_ib
inline float density_rate(const StepContext &ctx, std::int64_t i) {
  const FluidParticles &p = ctx.particles;
  const Vec3f xi = p.x[i], vi = p.v[i];
  float rate =
      p.rest_density[i] * (vi.dot(ctx.work.boundary_gradient[i]) - ctx.work.boundary_flux[i]);
  for (const FluidPair &q : ctx.neighbors.fluid.of(i))
    rate += q.mass_grad_factor * (vi - p.v[q.j]).dot(xi - p.x[q.j]);
  return rate;
}

template <class Residual>
void iterate(StepContext &ctx, std::vector<float> &total, int min_iterations, float tolerance,
             float to_stiffness, Residual &&residual, int &iterations, double &error) {
  FluidParticles &p = ctx.particles;
  Workspace &w = ctx.work;
  const auto n = static_cast<std::int64_t>(p.size());
  const float dt = ctx.dt;
  // A free-surface particle that is not being compressed keeps no stiffness from the last step:
  // re-applied whole, it would kick the particle off the surface, and expansion is no error
  // that the iterations would take back (the spray of a still tank).
#pragma omp parallel for schedule(static)
  for (std::int64_t i = 0; i < n; ++i)
    if (w.neighbour_count[i] < kMinNeighboursForDivergence && !(residual(i) > 0.0f)) total[i] = 0.0f;
  apply_stiffness(ctx, total, dt);  // warm start
  w.residual.resize(n);
  w.stiffness.resize(n);
  for (iterations = 0;; ++iterations) {
#pragma omp parallel for schedule(static)
    for (std::int64_t i = 0; i < n; ++i) w.residual[i] = residual(i);
    error = mean_compression(p, w.residual);
    if ((iterations >= min_iterations && error <= tolerance) ||
        iterations >= ctx.model.max_iterations)
      break;
#pragma omp parallel for schedule(static)
    for (std::int64_t i = 0; i < n; ++i) {
      w.stiffness[i] =
          std::max(kRelaxation * w.residual[i] * to_stiffness * w.factor[i], -total[i]);
      total[i] += w.stiffness[i];
    }
    apply_stiffness(ctx, w.stiffness, dt);
  }
}

}  // namespace

void Dfsph::compute_factor(StepContext &ctx) {
  FluidParticles &p = ctx.particles;
  const auto n = static_cast<std::int64_t>(p.size());
  ctx.work.factor.resize(n);
#pragma omp parallel for schedule(static)
  for (std::int64_t i = 0; i < n; ++i) {
    const Vec3f xi = p.x[i];
    Vec3f sum = p.rest_density[i] * ctx.work.boundary_gradient[i];
    float sum_squares = 0.0f;
    for (const FluidPair &q : ctx.neighbors.fluid.of(i)) {
      const Vec3f g = q.mass_grad_factor * (xi - p.x[q.j]);
      sum += g;
      sum_squares += g.squaredNorm();
    }
    const float denominator = sum.squaredNorm() + sum_squares;
    // A particle without neighbours cannot be corrected.
    ctx.work.factor[i] = denominator > 1e-12f * p.rest_density[i] ? 1.0f / denominator : 0.0f;
  }
}

void Dfsph::correct_divergence(StepContext &ctx) {
  compute_factor(ctx);
  const float dt = ctx.dt;
  auto residual = [&](std::int64_t i) {
    if (ctx.work.neighbour_count[i] < kMinNeighboursForDivergence) return 0.0f;
    return density_rate(ctx, i) * dt;  // density change over one step
  };
  iterate(ctx, ctx.particles.warm_divergence, 1, ctx.model.max_divergence_error, 1.0f / (dt * dt),
          residual, ctx.stats.divergence_iterations, ctx.stats.divergence_error);
}

void Dfsph::correct_density(StepContext &ctx) {
  FluidParticles &p = ctx.particles;
  const float dt = ctx.dt;
  auto residual = [&](std::int64_t i) {
    return p.density[i] + dt * density_rate(ctx, i) - p.rest_density[i];
  };
  iterate(ctx, p.warm_density, 2, ctx.model.max_density_error, 1.0f / (dt * dt), residual,
          ctx.stats.density_iterations, ctx.stats.density_error);
  const auto n = static_cast<std::int64_t>(p.size());
#pragma omp parallel for schedule(static)
  for (std::int64_t i = 0; i < n; ++i)
    p.pressure[i] = (p.warm_density[i] + p.warm_divergence[i]) * p.density[i] * p.density[i];
}

}  // namespace hydrolink::sph

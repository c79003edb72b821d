// Relaxed Jacobi iterations on the pressure Poisson equation in stiffness form, shared by the
// implicit solvers (DFSPH, IISPH): each iteration measures every particle's residual with the
// velocities as they stand (the matrix-free form: the pressure applied so far is in them) and
// updates
//   beta_i += w residual_i diagonal_i / dt^2,   beta_i >= 0,
// where diagonal_i is the method's inverse diagonal of the system. Pressure can push but not
// pull: these are projected Jacobi iterations for the complementarity problem rho* <= rho0,
// p >= 0, p (rho* - rho0) = 0. Each update uses the signed residual and the stiffness is
// projected back to >= 0, so stiffness carried over from the last step (the warm start) is
// taken back where the fluid no longer needs it. Signed Jacobi updates need relaxation to
// converge; w = 0.5 is the relaxed Jacobi factor of IISPH (Ihmsen et al. 2014, "Implicit
// incompressible SPH", IEEE TVCG 20(3)). (With increments clamped at zero instead, a whole warm
// start re-applies old collision impulses and the dam break blows up.)
//
// DFSPH's density solve can iterate by a preconditioned conjugate gradient instead
// (<density_method>cg, iterate_cg): the map from a stiffness increment d to the drop of the
// residual it causes,
//   A d = -dt Drho/Dt(dv),
//   dv_i = -dt (sum_j (d_i + d_j) m_j grad W_ij + rho0_i d_i sum_b V_b grad W_ib),
// is symmetric positive semi-definite when all particles have one mass (the density rate is the
// adjoint of the pressure term), so CG applies, with diagonal_ / dt^2 as its preconditioner. The
// particles that carry stiffness or are compressed take part. CG takes whole steps, which may
// drive a particle's stiffness below zero; when it converges, such stiffness is let go (set to
// 0), the velocities and residuals are brought up to date, and CG starts again from there, at
// most kProjections times, so beta >= 0 holds on exit. A particle that a step compresses joins
// in with its direction started afresh. Measured in a still tank (r = 5 mm, 16 diameters deep;
// docs/reliability.md): 9 iterations per step instead of Jacobi's 15, and half the motion.
#pragma once

#include "hydrolink/sph/mass_ratio.hpp"
#include "hydrolink/sph/parallel.hpp"
#include "hydrolink/sph/solvers/pressure_solver.hpp"

#include <algorithm>

namespace hydrolink::sph {

inline constexpr Parameter kMaxDensityError{
    "max_density_error", "%", 0.01, kPositive,
    "Density solve tolerance: average compression over all particles."};
inline constexpr Parameter kMaxIterations{
    "max_iterations", "", 100, {1, kInf, false, false},
    "Iteration cap of each solve; a step whose solve stops there above its tolerance is counted "
    "in summary.json.", Parameter::Kind::integer};

// Particles with fewer neighbours sit at the free surface (a full 3D neighbourhood at support
// 4 r holds about 33).
inline constexpr std::uint16_t kMinNeighboursForDivergence = 20;

// Drho_i/Dt = m_i sum_j (v_i - v_j) . grad W_ij + rho0_i sum_b V_b (v_i - v_b) . grad W_ib
// (mass_ratio.hpp), for the velocities v, with wall_flux_i = sum_b V_b v_b . grad W_ib
template <class MassRatio>
float density_rate(const StepContext &ctx, std::int64_t i, const std::vector<Vec3f> &v,
                   float wall_flux, MassRatio ratio) {
  const FluidParticles &p = ctx.particles;
  const Vec3f xi = p.x[i], vi = v[i];
  float rate = p.rest_density[i] * (vi.dot(ctx.work.boundary_gradient[i]) - wall_flux);
  for (const FluidPair &q : ctx.neighbors.fluid.of(i))
    rate += ratio(i, q.j) * q.mass_grad_factor * (vi - v[q.j]).dot(xi - p.x[q.j]);
  return rate;
}

// ... of the particles' velocities, with the walls as they move.
template <class MassRatio>
float density_rate(const StepContext &ctx, std::int64_t i, MassRatio ratio) {
  return density_rate(ctx, i, ctx.particles.v, ctx.work.boundary_flux[i], ratio);
}

class JacobiSolver : public PressureSolver {
 protected:
  struct Solve {
    std::vector<float> &total;  // the solve's stiffness, in: warm start, out: solution
    float warm_start;           // fraction of the last step's stiffness to start from
    int min_iterations;
    float tolerance;  // mean compression, fraction of rest density
    float dt;
    bool conjugate_gradient = false;  // iterate_cg; only with equal masses
  };
  struct Result {
    int iterations = 0;
    double error = 0.0;
    bool converged = true;
  };

  JacobiSolver(std::size_t state_arrays, const FluidModel &model)
      : PressureSolver(state_arrays),
        max_iterations_(static_cast<int>(model.parameters.number(kMaxIterations))) {}

  // The inverse diagonal of the system in the equations of mass_ratio.hpp (r_ij = m_i / m_j):
  //   diagonal_i = 1 / (|sum_j r_ij m_j grad W_ij + rho0_i sum_b V_b grad W_ib|^2
  //                     + sum_j r_ij^3 |m_j grad W_ij|^2),
  // 0 for a particle without neighbours (it cannot be corrected). With one mass this is DFSPH's
  // alpha_i and IISPH's -dt^2 / a_ii alike.
  void compute_diagonal(StepContext &ctx);
  // diagonal_ must hold the inverse diagonal; residual(i, ratio) is the particle's density
  // error, with ratio the r_ij of mass_ratio.hpp for density_rate.
  template <class Residual>
  Result iterate(StepContext &ctx, const Solve &solve, Residual &&residual);

  std::vector<float> diagonal_;

 private:
  template <class Residual, class MassRatio>
  Result iterate(StepContext &ctx, const Solve &solve, Residual &residual, MassRatio ratio);
  template <class Residual>
  Result iterate_cg(StepContext &ctx, const Solve &solve, Residual &residual);
  // Scales the warm start, and drops it for free-surface particles that are not compressed.
  template <class Residual, class MassRatio>
  void start_from_warm(StepContext &ctx, const Solve &solve, Residual &residual, MassRatio ratio);
  // A d of the conjugate gradient (see above) into response_, d = direction_.
  void stiffness_response(const StepContext &ctx, float dt);
  // CG over, with all stiffness applied: the particles with stiffness or compression take part;
  // sets the preconditioned residual and starts the directions anew. Returns r . z.
  double restart_directions(float to_stiffness, const std::vector<float> &total);

  static constexpr float kRelaxation = 0.5f;
  static constexpr int kProjections = 3;
  int max_iterations_;
  std::vector<float> residual_, increment_;
  std::vector<float> preconditioned_, direction_, response_;  // CG: z, d, A d
  std::vector<Vec3f> velocity_change_;                        // CG: dv of direction_
  std::vector<char> free_;                                    // CG: takes part
};

inline void JacobiSolver::compute_diagonal(StepContext &ctx) {
  FluidParticles &p = ctx.particles;
  const auto n = static_cast<std::int64_t>(p.size());
  diagonal_.resize(n);
  with_mass_ratios(ctx, [&](auto ratio) {
#pragma omp parallel for schedule(static)
    for (std::int64_t i = 0; i < n; ++i) {
      const Vec3f xi = p.x[i];
      Vec3f sum = p.rest_density[i] * ctx.work.boundary_gradient[i];
      float sum_squares = 0.0f;
      for (const FluidPair &q : ctx.neighbors.fluid.of(i)) {
        const float r = ratio(i, q.j);
        const Vec3f g = q.mass_grad_factor * (xi - p.x[q.j]);
        sum += r * g;
        sum_squares += r * r * r * g.squaredNorm();
      }
      const float denominator = sum.squaredNorm() + sum_squares;
      diagonal_[i] = denominator > 1e-12f * p.rest_density[i] ? 1.0f / denominator : 0.0f;
    }
  });
}

inline void JacobiSolver::stiffness_response(const StepContext &ctx, float dt) {
  const auto n = static_cast<std::int64_t>(ctx.particles.size());
  velocity_change_.resize(n);
  response_.resize(n);
  const EqualMasses ratio;
#pragma omp parallel for schedule(static)
  for (std::int64_t i = 0; i < n; ++i)
    velocity_change_[i] = -dt * stiffness_gradient(ctx, i, direction_, ratio);
  // The walls stand still for a velocity change.
#pragma omp parallel for schedule(static)
  for (std::int64_t i = 0; i < n; ++i)
    response_[i] = -dt * density_rate(ctx, i, velocity_change_, 0.0f, ratio);
}

inline double JacobiSolver::restart_directions(float to_stiffness,
                                               const std::vector<float> &total) {
  const std::size_t n = residual_.size();
  free_.resize(n);
  preconditioned_.resize(n);
  direction_.resize(n);
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    free_[i] = total[i] > 0.0f || residual_[i] > 0.0f;
    preconditioned_[i] = free_[i] ? residual_[i] * diagonal_[i] * to_stiffness : 0.0f;
    direction_[i] = preconditioned_[i];
  }
  return deterministic_sum(
      n, [&](std::size_t i) { return double(residual_[i]) * preconditioned_[i]; });
}

template <class Residual>
JacobiSolver::Result JacobiSolver::iterate(StepContext &ctx, const Solve &solve,
                                           Residual &&residual) {
  if (solve.conjugate_gradient && ctx.equal_masses) return iterate_cg(ctx, solve, residual);
  return with_mass_ratios(ctx, [&](auto ratio) { return iterate(ctx, solve, residual, ratio); });
}

template <class Residual, class MassRatio>
void JacobiSolver::start_from_warm(StepContext &ctx, const Solve &solve, Residual &residual,
                                   MassRatio ratio) {
  std::vector<float> &total = solve.total;
  const auto n = static_cast<std::int64_t>(ctx.particles.size());
  // A free-surface particle that is not being compressed keeps no stiffness from the last step:
  // re-applied, it would kick the particle off the surface, and expansion is no error that the
  // iterations would take back (the spray of a still tank).
#pragma omp parallel for schedule(static)
  for (std::int64_t i = 0; i < n; ++i)
    total[i] =
        ctx.work.neighbour_count[i] < kMinNeighboursForDivergence && !(residual(i, ratio) > 0.0f)
            ? 0.0f
            : solve.warm_start * total[i];
  apply_stiffness(ctx, total, solve.dt);
}

template <class Residual, class MassRatio>
JacobiSolver::Result JacobiSolver::iterate(StepContext &ctx, const Solve &solve, Residual &residual,
                                           MassRatio ratio) {
  FluidParticles &p = ctx.particles;
  const auto n = static_cast<std::int64_t>(p.size());
  std::vector<float> &total = solve.total;
  const float to_stiffness = 1.0f / (solve.dt * solve.dt);
  start_from_warm(ctx, solve, residual, ratio);
  residual_.resize(n);
  increment_.resize(n);
  Result r;
  for (;; ++r.iterations) {
#pragma omp parallel for schedule(static)
    for (std::int64_t i = 0; i < n; ++i) residual_[i] = residual(i, ratio);
    r.error = mean_compression(p, residual_);
    if (r.iterations >= solve.min_iterations && r.error <= solve.tolerance) break;
    if (r.iterations >= max_iterations_) {
      r.converged = false;
      break;
    }
#pragma omp parallel for schedule(static)
    for (std::int64_t i = 0; i < n; ++i) {
      increment_[i] = std::max(kRelaxation * residual_[i] * to_stiffness * diagonal_[i], -total[i]);
      total[i] += increment_[i];
    }
    apply_stiffness(ctx, increment_, solve.dt);
  }
  return r;
}

template <class Residual>
JacobiSolver::Result JacobiSolver::iterate_cg(StepContext &ctx, const Solve &solve,
                                              Residual &residual) {
  FluidParticles &p = ctx.particles;
  const auto n = static_cast<std::int64_t>(p.size());
  std::vector<float> &total = solve.total;
  const float to_stiffness = 1.0f / (solve.dt * solve.dt);
  const EqualMasses ratio;
  start_from_warm(ctx, solve, residual, ratio);
  std::vector<float> &r = residual_, &delta = increment_;  // residual, stiffness not yet applied
  r.resize(n);
  delta.assign(n, 0.0f);
  const auto measure = [&] {
#pragma omp parallel for schedule(static)
    for (std::int64_t i = 0; i < n; ++i) r[i] = residual(i, ratio);
  };
  // Applies delta to the velocities, letting go of stiffness below zero.
  const auto settle = [&] {
#pragma omp parallel for schedule(static)
    for (std::int64_t i = 0; i < n; ++i) {
      const float next = std::max(total[i] + delta[i], 0.0f);
      delta[i] = next - total[i];
      total[i] = next;
    }
    apply_stiffness(ctx, delta, solve.dt);
    std::fill(delta.begin(), delta.end(), 0.0f);
  };
  measure();
  double rz = restart_directions(to_stiffness, total);
  Result out;
  int projections = 0;
  for (;; ++out.iterations) {
    out.error = mean_compression(p, r);
    if (out.iterations >= solve.min_iterations && out.error <= solve.tolerance) {
      bool pulling = false;
      for (std::int64_t i = 0; i < n; ++i) pulling |= total[i] + delta[i] < 0.0f;
      if (!pulling || projections == kProjections) break;
      ++projections;
      settle();
      measure();
      rz = restart_directions(to_stiffness, total);
      continue;
    }
    if (out.iterations >= max_iterations_) {
      out.converged = false;
      break;
    }
    stiffness_response(ctx, solve.dt);
    const double dAd =
        deterministic_sum(n, [&](std::size_t i) { return double(direction_[i]) * response_[i]; });
    if (!(dAd > 0.0)) {  // no direction left: the error stands as it is
      out.converged = out.error <= solve.tolerance;
      break;
    }
    const auto step = static_cast<float>(rz / dAd);
#pragma omp parallel for schedule(static)
    for (std::int64_t i = 0; i < n; ++i) {
      delta[i] += step * direction_[i];
      r[i] -= step * response_[i];
      // A particle that the step compressed joins in, its direction starting afresh.
      free_[i] |= r[i] > 0.0f;
      preconditioned_[i] = free_[i] ? r[i] * diagonal_[i] * to_stiffness : 0.0f;
    }
    const double rz_next =
        deterministic_sum(n, [&](std::size_t i) { return double(r[i]) * preconditioned_[i]; });
    const auto beta = static_cast<float>(rz_next / rz);
    rz = rz_next;
#pragma omp parallel for schedule(static)
    for (std::int64_t i = 0; i < n; ++i)
      direction_[i] = preconditioned_[i] + beta * direction_[i];
  }
  settle();
  return out;
}

}  // namespace hydrolink::sph

#include "hydrolink/sph/forces/implicit_viscosity.hpp"

#include "hydrolink/sph/forces/morris_laplacian.hpp"
#include "hydrolink/sph/parallel.hpp"

#include <Eigen/LU>

#include <cmath>

namespace hydrolink::sph {
namespace {

double dot(const std::vector<Vec3f> &a, const std::vector<Vec3f> &b) {
  return deterministic_sum(a.size(), [&](std::size_t i) { return double(a[i].dot(b[i])); });
}

}  // namespace

template <class Weights>
void ImplicitViscosity::build_rhs_and_preconditioner(const StepContext &ctx, const Weights &w) {
  const FluidParticles &p = ctx.particles;
  const float dt = ctx.dt, eps = epsilon_;
  const auto n = static_cast<std::int64_t>(p.size());
  b_.resize(n);
  inverse_diagonal_.resize(n);
  first_pair_.resize(n + 1);
  first_wall_pair_.resize(n + 1);
  first_pair_[0] = first_wall_pair_[0] = 0;
  for (std::int64_t i = 0; i < n; ++i) {
    first_pair_[i + 1] = first_pair_[i] + ctx.neighbors.fluid.of(i).size();
    first_wall_pair_[i + 1] = first_wall_pair_[i] + ctx.neighbors.boundary.of(i).size();
  }
  pair_coefficient_.resize(first_pair_[n]);
  wall_coefficient_.resize(first_wall_pair_[n]);
#pragma omp parallel for schedule(static)
  for (std::int64_t i = 0; i < n; ++i) {
    const Vec3f xi = p.x[i];
    Eigen::Matrix3f diagonal = Eigen::Matrix3f::Zero();
    float *c_pair = pair_coefficient_.data() + first_pair_[i];
    for (const FluidPair &q : ctx.neighbors.fluid.of(i)) {
      const Vec3f r = xi - p.x[q.j];
      const float c = w.pair(i, q.j, r) *
                      morris_coefficient(pair_viscosity(p, i, q.j), r, eps, q.mass_grad_factor);
      *c_pair++ = c;
      diagonal += c * (r * r.transpose());
    }
    Vec3f wall_velocity_term = Vec3f::Zero();
    const float wall = wall_viscosity(p, i, wall_nu_);
    float *c_wall = wall_coefficient_.data() + first_wall_pair_[i];
    for (const BoundaryPair &q : ctx.neighbors.boundary.of(i)) {
      const Vec3f r = xi - ctx.boundary.x[q.b];
      const float c = w.wall(i, r) * morris_coefficient(wall, r, eps, q.volume_grad_factor);
      *c_wall++ = c;
      diagonal += c * (r * r.transpose());
      wall_velocity_term += (c * ctx.boundary.velocity[q.b].dot(r)) * r;
    }
    // Row i of the system times m_i: m_i (v_i - dt sum c (v_i - v_j).x x) = m_i v*_i minus the
    // known wall velocities' share.
    b_[i] = p.mass[i] * (p.v[i] - dt * wall_velocity_term);
    inverse_diagonal_[i] = (p.mass[i] * (Eigen::Matrix3f::Identity() - dt * diagonal)).inverse();
  }
}

void ImplicitViscosity::multiply(const StepContext &ctx, const std::vector<Vec3f> &v,
                                 std::vector<Vec3f> &y) const {
  const FluidParticles &p = ctx.particles;
  const float dt = ctx.dt;
  const auto n = static_cast<std::int64_t>(p.size());
  y.resize(n);
#pragma omp parallel for schedule(static)
  for (std::int64_t i = 0; i < n; ++i) {
    const Vec3f xi = p.x[i], vi = v[i];
    Vec3f a = Vec3f::Zero();
    const float *c_pair = pair_coefficient_.data() + first_pair_[i];
    for (const FluidPair &q : ctx.neighbors.fluid.of(i)) {
      const Vec3f r = xi - p.x[q.j];
      a += (*c_pair++ * (vi - v[q.j]).dot(r)) * r;
    }
    const float *c_wall = wall_coefficient_.data() + first_wall_pair_[i];
    for (const BoundaryPair &q : ctx.neighbors.boundary.of(i)) {
      const Vec3f r = xi - ctx.boundary.x[q.b];
      a += (*c_wall++ * vi.dot(r)) * r;
    }
    y[i] = p.mass[i] * (vi - dt * a);
  }
}

ImplicitViscosityResult ImplicitViscosity::solve(StepContext &ctx, const IsotropicWeights *weights,
                                                 std::vector<Vec3f> &warm_start,
                                                 std::vector<Vec3f> &iterate) {
  return with_pair_weights(
      weights, [&](const auto &w) { return solve_weighed(ctx, w, warm_start, iterate); });
}

template <class Weights>
ImplicitViscosityResult ImplicitViscosity::solve_weighed(StepContext &ctx, const Weights &w,
                                                         std::vector<Vec3f> &warm_start,
                                                         std::vector<Vec3f> &iterate) {
  FluidParticles &p = ctx.particles;
  const std::size_t n = p.size();
  ImplicitViscosityResult result;
  if (n == 0) return result;
  build_rhs_and_preconditioner(ctx, w);
  const double b_norm = std::sqrt(dot(b_, b_));
  if (b_norm == 0.0) {  // everything at rest: v = 0 solves it exactly
    std::fill(p.v.begin(), p.v.end(), Vec3f::Zero());
    std::fill(warm_start.begin(), warm_start.end(), Vec3f::Zero());
    iterate.assign(n, Vec3f::Zero());
    return result;
  }
  // v starts from v* plus the last step's correction; r = b - A v.
  std::vector<Vec3f> &v = warm_start;  // reused: v in the loop, v - v* at the end
  predicted_.assign(p.v.begin(), p.v.end());
  for (std::size_t i = 0; i < n; ++i) v[i] = predicted_[i] + warm_start[i];
  multiply(ctx, v, q_);
  r_.resize(n);
  z_.resize(n);
  d_.resize(n);
  for (std::size_t i = 0; i < n; ++i) r_[i] = b_[i] - q_[i];
  const auto precondition = [&] {
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n; ++i) z_[i] = inverse_diagonal_[i] * r_[i];
  };
  precondition();
  d_ = z_;
  double rz = dot(r_, z_);
  // The velocities end up off by r_i / m_i (see the end), so the residual is measured as that,
  // in the kinetic-energy norm, against the predicted velocities and the block-Jacobi estimate
  // D^-1 b (which carries the walls' velocities): sqrt(sum r_i.r_i / m_i / sum m_i (|v*_i|^2 +
  // |D_i^-1 b_i|^2)). |r| / |b| would not do: with a stiff fluid the diagonal is
  // m (1 + dt nu / h^2 ...), thousands of times m, and walls moving under it put that factor
  // times their velocity into b.
  const double scale = deterministic_sum(n, [&](std::size_t i) {
    return double(p.mass[i]) * (double(predicted_[i].squaredNorm()) +
                                double((inverse_diagonal_[i] * b_[i]).squaredNorm()));
  });
  const auto relative_residual = [&] {
    return std::sqrt(
        deterministic_sum(
            n, [&](std::size_t i) { return double(r_[i].squaredNorm()) / double(p.mass[i]); }) /
        scale);
  };
  double residual = relative_residual();
  while (residual > tolerance_ && result.iterations < max_iterations_) {
    multiply(ctx, d_, q_);
    const double dq = dot(d_, q_);
    if (!(dq > 0.0)) break;  // the direction lost its curvature in float: stop where we are
    const auto alpha = static_cast<float>(rz / dq);
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n; ++i) {
      v[i] += alpha * d_[i];
      r_[i] -= alpha * q_[i];
    }
    ++result.iterations;
    residual = relative_residual();
    precondition();
    const double rz_next = dot(r_, z_);
    const auto beta = static_cast<float>(rz_next / rz);
    rz = rz_next;
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n; ++i) d_[i] = z_[i] + beta * d_[i];
  }
  result.converged = residual <= tolerance_;
  result.residual = residual;
  // The iterate v meets the system to the tolerance, so M (v - v*) differs from dt M a(v) by the
  // residual, momentum that no pair gave. v* + dt a(v) = v + (b - A v) / m_i has the momentum of
  // the pair and wall terms at v exactly, as the explicit force has; the walls' reaction is taken
  // at v too.
  multiply(ctx, v, q_);
  iterate.assign(v.begin(), v.end());
  for (std::size_t i = 0; i < n; ++i) {
    p.v[i] = result.converged ? v[i] + (b_[i] - q_[i]) / p.mass[i] : v[i];
    v[i] -= predicted_[i];
  }
  return result;
}

}  // namespace hydrolink::sph

// Implicit viscosity after Weiler, Koschier, Brand & Bender (2018), "A Physically Consistent
// Implicit Viscosity Solver for SPH Fluids", Computer Graphics Forum 37(2), eq. (12) to (14):
// the new velocities v solve
//   v_i - dt a_i(v) = v*_i,   a_i(v) = sum_j c_ij (v_ij . x_ij) x_ij + sum_b c_ib ((v_i - v_b) .
//   x_ib) x_ib
// with the Laplacian of morris_laplacian.hpp (its pair coefficients weighed by
// isotropic_weights.hpp where <viscosity_isotropy> is on) and v* the predicted velocities.
// Multiplied by m_i the system is M + dt L with L a sum of symmetric positive semi-definite 3x3
// pair blocks (m_i c_ij = m_j c_ji), so it is symmetric positive definite for any dt: stable at
// any viscosity. It is solved matrix-free by conjugate gradients with a 3x3 block-Jacobi
// preconditioner, warm-started from the last step's v - v*, with every reduction over fixed
// blocks (parallel.hpp) so that the result is the same for any thread count.
#pragma once

#include "hydrolink/sph/forces/isotropic_weights.hpp"
#include "hydrolink/sph/step_context.hpp"

#include <Eigen/Core>
#include <utility>
#include <vector>

namespace hydrolink::sph {

struct ImplicitViscosityResult {
  int iterations = 0;
  bool converged = true;
  double residual = 0.0;  // at the end, r = b - A v: see solve()
};

class ImplicitViscosity {
 public:
  ImplicitViscosity(float epsilon, std::vector<float> wall_nu, float tolerance, int max_iterations)
      : epsilon_(epsilon),
        wall_nu_(std::move(wall_nu)),
        tolerance_(tolerance),
        max_iterations_(max_iterations) {}

  // Replaces ctx.particles.v (the predicted velocities) by v* + dt a(v), v the solution, which
  // goes to `iterate` (the velocities the walls' reaction is taken at). warm_start holds the
  // last step's v - v* on entry (zero on the first step) and this step's on return. The pair
  // terms are weighed by `weights`, or not at all where it is null.
  ImplicitViscosityResult solve(StepContext &ctx, const IsotropicWeights *weights,
                                std::vector<Vec3f> &warm_start, std::vector<Vec3f> &iterate);

 private:
  // y = (M + dt L) v, the boundary velocities left out (they are in the right-hand side).
  void multiply(const StepContext &ctx, const std::vector<Vec3f> &v, std::vector<Vec3f> &y) const;
  // Also keeps every pair's c_ij, weighed by w, for multiply().
  template <class Weights>
  void build_rhs_and_preconditioner(const StepContext &ctx, const Weights &w);
  template <class Weights>
  ImplicitViscosityResult solve_weighed(StepContext &ctx, const Weights &w,
                                        std::vector<Vec3f> &warm_start,
                                        std::vector<Vec3f> &iterate);

  float epsilon_;               // 0.01 h^2
  std::vector<float> wall_nu_;  // per fluid: the wall term's viscosity (wall_viscosity())
  float tolerance_;
  int max_iterations_;
  // Scratch of the solve: the predicted velocities, right-hand side, residual, preconditioned
  // residual, search direction, its product, and the inverse diagonal blocks.
  std::vector<Vec3f> predicted_, b_, r_, z_, d_, q_;
  std::vector<Eigen::Matrix3f> inverse_diagonal_;
  // c_ij of each particle's fluid and wall pairs, in pair order, from first_*[i] on.
  std::vector<float> pair_coefficient_, wall_coefficient_;
  std::vector<std::size_t> first_pair_, first_wall_pair_;
};

}  // namespace hydrolink::sph

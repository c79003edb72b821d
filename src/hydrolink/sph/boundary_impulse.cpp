#include "hydrolink/sph/boundary_impulse.hpp"

#include "hydrolink/sph/forces/viscosity.hpp"
#include "hydrolink/sph/parallel.hpp"

#include <Eigen/Geometry>

namespace hydrolink::sph {
namespace {

// Impulse fluid particle i received from boundary particle q.b: Akinci's pressure term
// -m_i rho0_i (sum dt beta_i) V_b grad W_ib plus the viscous wall term m_i dt a_ib.
Vec3f impulse_on_fluid(const StepContext &ctx, std::size_t i, const BoundaryPair &q, float eps) {
  const FluidParticles &p = ctx.particles;
  const Vec3f r = p.x[i] - ctx.boundary.x[q.b];
  Vec3f j = (-p.rest_density[i] * ctx.work.pressure_impulse[i] * q.volume_grad_factor) * r;
  if (!ctx.work.viscosity_velocity.empty()) {
    const Vec3f dv = ctx.work.viscosity_velocity[i] - ctx.boundary.velocity[q.b];
    j += (ctx.dt * kMorrisDimensionFactor) *
         morris_term(wall_viscosity(p, i), dv, r, eps, q.volume_grad_factor);
  }
  return p.mass[i] * j;
}

}  // namespace

void sum_boundary_impulses(const StepContext &ctx, std::vector<BoundaryImpulse> &out) {
  const std::size_t n = ctx.particles.size(), owners = ctx.boundary.owner_count;
  const std::size_t blocks = (n + kReductionBlock - 1) / kReductionBlock;
  const float eps = morris_epsilon(ctx.model);
  std::vector<BoundaryImpulse> partial(blocks * owners);
#pragma omp parallel for schedule(static)
  for (std::size_t block = 0; block < blocks; ++block) {
    BoundaryImpulse *sums = partial.data() + block * owners;
    const std::size_t end = std::min(n, (block + 1) * kReductionBlock);
    for (std::size_t i = block * kReductionBlock; i < end; ++i)
      for (const BoundaryPair &q : ctx.neighbors.boundary.of(i)) {
        const Vec3d on_owner = -impulse_on_fluid(ctx, i, q, eps).cast<double>();
        BoundaryImpulse &s = sums[ctx.boundary.owner[q.b]];
        s.linear += on_owner;
        s.angular += ctx.boundary.x[q.b].cast<double>().cross(on_owner);
      }
  }
  out.assign(owners, {});
  for (std::size_t block = 0; block < blocks; ++block)
    for (std::size_t k = 0; k < owners; ++k) {
      out[k].linear += partial[block * owners + k].linear;
      out[k].angular += partial[block * owners + k].angular;
    }
}

}  // namespace hydrolink::sph

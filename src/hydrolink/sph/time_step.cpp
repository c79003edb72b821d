#include "hydrolink/sph/time_step.hpp"

#include "hydrolink/sph/parallel.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace hydrolink::sph {

DivergenceError::DivergenceError(double t, std::int32_t id, const Vec3f &x, float v, float limit)
    : std::runtime_error(fmt::format(
          "simulation diverged at t = {:.6f} s: fluid particle {} at ({:.4g}, {:.4g}, {:.4g}) m "
          "moves at {:.4g} m/s (limit {:.4g} m/s = cfl * 2 r / min_time_step)",
          t, id, x.x(), x.y(), x.z(), v, limit)),
      time(t),
      particle(id),
      position(x),
      speed(v) {}

float choose_time_step(const StepContext &ctx, float bound, float limit, double time) {
  const FluidParticles &p = ctx.particles;
  const FluidModel &m = ctx.model;
  float dt = std::min({m.max_time_step, bound, limit});
  if (p.size() == 0) return dt;
  auto speed = [&](std::size_t i) { return (p.v[i] + ctx.dt * p.a[i]).norm(); };
  const std::size_t fastest = deterministic_argmax(p.size(), speed);
  const float v = speed(fastest);
  if (!std::isfinite(v) || v > m.speed_limit())
    throw DivergenceError(time, p.id[fastest], p.x[fastest], v, m.speed_limit());
  // A moving body must not pass through the fluid's particles in one step either.
  const float fastest_speed = std::max(v, ctx.boundary.max_speed);
  if (fastest_speed > 0.0f) dt = std::min(dt, m.cfl * m.diameter() / fastest_speed);
  dt = std::max(dt, std::min(m.min_time_step, limit));
  // Split what is left before the limit into two equal steps rather than leave a sliver.
  if (limit > dt && limit < 2.0f * dt) dt = 0.5f * limit;
  return dt;
}

}  // namespace hydrolink::sph

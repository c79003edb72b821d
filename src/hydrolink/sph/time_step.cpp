#include "hydrolink/sph/time_step.hpp"

#include "hydrolink/sph/parallel.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace hydrolink::sph {

DivergenceError::DivergenceError(double t, std::string c, const std::string &detail)
    : std::runtime_error(
          fmt::format("simulation diverged at t = {:.6f} s ({} check): {}", t, c, detail)),
      time(t),
      check(std::move(c)) {}

float gravity_time_step(const FluidModel &m) {
  const float g = m.gravity.norm();
  return g > 0.0f ? kGravityStepFactor * std::sqrt(m.diameter() / g)
                  : std::numeric_limits<float>::infinity();
}

float capillary_time_step(const FluidModel &m) {
  float dt = std::numeric_limits<float>::infinity();
  const float volume = m.diameter() * m.diameter() * m.diameter();
  for (const FluidModel::Material &k : m.materials)
    if (k.surface_tension > 0.0f)
      dt = std::min(dt, std::sqrt(k.rest_density * volume /
                                  (2.0f * std::numbers::pi_v<float> * k.surface_tension)));
  return dt;
}

float choose_time_step(const StepContext &ctx, float bound, float limit, TimeStepBound limit_kind,
                       double time) {
  const FluidParticles &p = ctx.particles;
  const FluidModel &m = ctx.model;
  TimeStepBound &by = ctx.stats.limited_by;
  float dt = m.max_time_step;
  by = TimeStepBound::max_time_step;
  // Shortens the step to `candidate` when that is shorter, recording which bound decided it.
  const auto tighten = [&](float candidate, TimeStepBound bound_kind) {
    if (candidate < dt) dt = candidate, by = bound_kind;
  };
  tighten(gravity_time_step(m), TimeStepBound::gravity);
  tighten(capillary_time_step(m), TimeStepBound::capillary);
  tighten(bound, TimeStepBound::solver);
  tighten(limit, limit_kind);
  if (p.size() == 0) return dt;
  auto speed = [&](std::size_t i) { return (p.v[i] + ctx.previous_dt * p.a[i]).norm(); };
  const std::size_t fastest = deterministic_argmax(p.size(), speed);
  const float v = speed(fastest);
  if (!std::isfinite(v) || v > m.speed_limit())
    throw DivergenceError(
        time, "speed",
        fmt::format("fluid particle {} at ({:.4g}, {:.4g}, {:.4g}) m moves at {:.4g} m/s (limit "
                    "{:.4g} m/s = cfl * 2 r / min_time_step)",
                    p.id[fastest], p.x[fastest].x(), p.x[fastest].y(), p.x[fastest].z(), v,
                    m.speed_limit()));
  // A moving body must not pass through the fluid's particles in one step either.
  const float fastest_speed = std::max(v, ctx.boundary.max_speed);
  if (fastest_speed > 0.0f) tighten(m.cfl * m.diameter() / fastest_speed, TimeStepBound::cfl);
  const float floor = std::min(m.min_time_step, limit);
  if (dt < floor) dt = floor, by = TimeStepBound::min_time_step;
  // Split what is left before the limit into two equal steps rather than leave a sliver.
  if (limit > dt && limit < 2.0f * dt) dt = 0.5f * limit, by = TimeStepBound::output;
  return dt;
}

}  // namespace hydrolink::sph

#include "hydrolink/sph/solvers/wcsph.hpp"

#include "hydrolink/input_error.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace hydrolink::sph {
namespace {

// Ten times the free-fall speed over the fluid's height: density variations near 1 %.
float automatic_speed_of_sound(const FluidModel &model, const FluidParticles &p) {
  const float g = model.gravity.norm();
  if (g == 0.0f || p.size() == 0) return 0.0f;
  const Vec3f up = -model.gravity / g;
  float lo = up.dot(p.x[0]), hi = lo;
  for (const Vec3f &x : p.x) lo = std::min(lo, up.dot(x)), hi = std::max(hi, up.dot(x));
  return static_cast<float>(10.0 * std::sqrt(2.0 * g * (hi - lo + model.diameter())));
}

}  // namespace

Wcsph::Wcsph(const FluidModel &model, const FluidParticles &particles)
    : automatic_(model.parameters.number(kSpeedOfSound) == 0.0),
      speed_of_sound_(automatic_ ? automatic_speed_of_sound(model, particles)
                                 : static_cast<float>(model.parameters.number(kSpeedOfSound))),
      tait_exponent_(static_cast<float>(model.parameters.number(kTaitExponent))),
      max_time_step_(model.cfl * model.diameter() / speed_of_sound_) {
  if (speed_of_sound_ == 0.0f)
    throw InputError("<speed_of_sound>: WCSPH needs a speed of sound when there is no gravity");
  if (max_time_step_ < model.min_time_step)
    throw InputError(fmt::format(
        "<min_time_step>: WCSPH with a speed of sound of {:.4g} m/s needs time steps of {:.3g} s "
        "(cfl * 2 r / c), below min_time_step = {:.3g} s",
        speed_of_sound_, max_time_step_, model.min_time_step));
}

std::string Wcsph::describe() const {
  return fmt::format("speed of sound {:.4g} m/s{}, time step <= {:.3g} s", speed_of_sound_,
                     automatic_ ? " (automatic)" : "", max_time_step_);
}

void Wcsph::correct_density(StepContext &ctx) {
  FluidParticles &p = ctx.particles;
  const auto n = static_cast<std::int64_t>(p.size());
  const float c2 = speed_of_sound_ * speed_of_sound_;
  const float gamma = tait_exponent_;
  stiffness_.resize(n);
  residual_.resize(n);
#pragma omp parallel for schedule(static)
  for (std::int64_t i = 0; i < n; ++i) {
    const float rho0 = p.rest_density[i], rho = p.density[i];
    const float pressure = std::max(0.0f, rho0 * c2 / gamma * (std::pow(rho / rho0, gamma) - 1.0f));
    p.pressure[i] = pressure;
    stiffness_[i] = pressure / (rho * rho);
    residual_[i] = rho - rho0;
  }
  ctx.stats.density_error = mean_compression(p, residual_);
  ctx.stats.density_iterations = 0;
  apply_stiffness(ctx, stiffness_, ctx.dt);
}

}  // namespace hydrolink::sph

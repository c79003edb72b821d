#include "hydrolink/sph/forces/air_drag.hpp"
#include "hydrolink/sph/kernel.hpp"

#include <fmt/format.h>
#include <algorithm>
#include <cmath>
#include <numbers>

namespace hydrolink::sph {
namespace {

// The Taylor analogy breakup constants (O'Rourke & Amsden 1987), as Gissler et al. use them.
constexpr float kCF = 1.0f / 3.0f, kCk = 8.0f, kCd = 5.0f, kCb = 0.5f;
constexpr float kPi = std::numbers::pi_v<float>;

// Lattice points of spacing `spacing` closer than `support` to a point of the lattice, itself
// excluded: the neighbours of a particle inside the fluid at rest.
float lattice_neighbours(float support, float spacing) {
  int count = 0;
  for_each_lattice_distance(support, spacing, [&](double r) { count += r > 0.0 && r < support; });
  return static_cast<float>(count);
}

float sphere_drag_coefficient(float reynolds) {
  if (reynolds > 1000.0f) return 0.424f;
  return 24.0f / reynolds * (1.0f + std::pow(reynolds, 2.0f / 3.0f) / 6.0f);
}

// The TAB peak factor c_def of a drop of radius L, rest density rho0, kinematic viscosity nu
// and surface tension sigma > 0.
float deformation_peak(float L, float rho0, float nu, float sigma) {
  const float inverse_td = 0.5f * kCd * nu / (L * L);
  const float omega_squared = kCk * sigma / (rho0 * L * L * L) - inverse_td * inverse_td;
  if (!(omega_squared > 0.0f)) return 1.0f;
  return 1.0f + std::exp(-kPi * inverse_td / std::sqrt(omega_squared));
}

}  // namespace

std::unique_ptr<Force> AirDrag::make(const FluidModel &model) {
  if (!model.air.present) return nullptr;
  return std::make_unique<AirDrag>(model);
}

AirDrag::AirDrag(const FluidModel &model)
    : air_(model.air),
      materials_(model.materials),
      full_neighbours_(lattice_neighbours(model.support(), model.diameter())) {}

std::string AirDrag::describe() const {
  return fmt::format(
      "air {:.3g} kg/m^3, nu {:.3g} m^2/s, wind ({:.3g}, {:.3g}, {:.3g}) m/s; a particle with "
      "{:.0f} or more neighbours is fully occluded",
      air_.density, air_.viscosity, air_.velocity.x(), air_.velocity.y(), air_.velocity.z(),
      2.0f / 3.0f * full_neighbours_);
}

float AirDrag::drag_factor(const StepContext &ctx, std::size_t i, const Vec3f &direction,
                           float speed) const {
  const FluidParticles &p = ctx.particles;
  const float rho0 = p.rest_density[i], volume = p.mass[i] / rho0;
  const float L = std::cbrt(0.75f / kPi * volume);
  const float sigma = materials_[p.phase[i]].surface_tension;
  const float y = sigma > 0.0f
                      ? std::min(1.0f, kCF * air_.density * speed * speed * L *
                                           deformation_peak(L, rho0, p.viscosity[i], sigma) /
                                           (kCk * kCb * sigma))
                      : 0.0f;
  const float reynolds = std::max(2.0f * L * speed / air_.viscosity, 0.1f);
  const float drop_coefficient = sphere_drag_coefficient(reynolds) * (1.0f + 2.632f * y);
  const float drop_radius = L * (1.0f + kCb * y);
  const float drop_area = kPi * drop_radius * drop_radius;

  const float f = std::min(
      1.0f, static_cast<float>(ctx.work.neighbour_count[i]) / (2.0f / 3.0f * full_neighbours_));
  const float coefficient = (1.0f - f) * drop_coefficient + f;
  float shielded = 0.0f;  // max_j u^ . (x_i - x_j)^
  for (const FluidPair &q : ctx.neighbors.fluid.of(i)) {
    const Vec3f r = p.x[i] - p.x[q.j];
    const float distance = r.norm();
    if (distance > 0.0f) shielded = std::max(shielded, direction.dot(r) / distance);
  }
  const float area = (1.0f - shielded) * ((1.0f - f) * drop_area + f * std::cbrt(volume * volume));
  return 0.5f * air_.density * coefficient * area / p.mass[i];
}

void AirDrag::correct_velocity(StepContext &ctx) {
  FluidParticles &p = ctx.particles;
  const auto n = static_cast<std::int64_t>(p.size());
  std::vector<Vec3f> &dv = velocity_change_;
  dv.resize(n);
  const float dt = ctx.dt;
#pragma omp parallel for schedule(static)
  for (std::int64_t i = 0; i < n; ++i) {
    const Vec3f u = air_.velocity - p.v[i];
    const float speed = u.norm();
    dv[i] = Vec3f::Zero();
    if (!(speed > 0.0f)) continue;
    const float s = dt * drag_factor(ctx, i, u / speed, speed) * speed;
    dv[i] = (s / (1.0f + s)) * u;
    p.v[i] += dv[i];
  }
  // In particle order, so the figures are the same for any thread count. The work is the
  // kinetic energy the change made, (v - dv / 2) . dv per unit mass.
  Vec3 impulse = Vec3::Zero();
  double work = 0.0;
  for (std::int64_t i = 0; i < n; ++i) {
    const Vec3 change = dv[i].cast<double>();
    impulse += double(p.mass[i]) * change;
    work += double(p.mass[i]) * (p.v[i].cast<double>() - 0.5 * change).dot(change);
  }
  ctx.stats.air_impulse = impulse;
  ctx.stats.forces_work += work;
}

}  // namespace hydrolink::sph

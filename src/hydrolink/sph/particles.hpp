// Structure-of-arrays state of the fluid particles, shared by every stage. What one stage alone
// carries from step to step (a solver's warm start) is that stage's own (see Stage).
#pragma once

#include "hydrolink/sph/types.hpp"

#include <cstdint>
#include <span>
#include <tuple>
#include <vector>

namespace hydrolink::sph {

struct FluidParticles {
  std::vector<Vec3f> x;         // position, m
  std::vector<Vec3f> v;         // velocity, m/s
  std::vector<Vec3f> a;         // non-pressure acceleration of the current step, m/s^2
  std::vector<float> density;   // SPH density, kg/m^3
  std::vector<float> pressure;  // Pa
  std::vector<float> mass;      // kg
  std::vector<float> rest_density;
  std::vector<float> viscosity;  // kinematic, m^2/s
  // Unique, stable across reorders and never reused (particles enter and leave: emitters,
  // sinks); the output order key.
  std::vector<std::int32_t> id;
  std::vector<std::uint8_t> phase;

  std::size_t size() const { return x.size(); }
  // Every per-particle array, for code that treats them all alike (reordering, checkpoints).
  template <class Self>
  static auto arrays_of(Self &p) {
    return std::tie(p.x, p.v, p.a, p.density, p.pressure, p.mass, p.rest_density, p.viscosity,
                    p.id, p.phase);
  }

  auto arrays() { return arrays_of(*this); }
  auto arrays() const { return arrays_of(*this); }
  void add(const Vec3f &position, float m, float rho0, float nu, std::uint8_t phase_index);
  // Reorders every array: new[i] = old[order[i]].
  void permute(std::span<const std::uint32_t> order);
  // Keeps the particles whose flag is false, in order; returns the kept (old) indices.
  std::vector<std::uint32_t> remove_if(const std::vector<bool> &remove);
  // Indices in increasing id: the order outputs list the particles in.
  std::vector<std::uint32_t> id_order() const;
};

// Kinetic plus potential energy of particle i in gravity g, J (potential zero at the origin).
inline double mechanical_energy(const FluidParticles &p, std::size_t i, const Vec3 &g) {
  return double(p.mass[i]) * (0.5 * double(p.v[i].squaredNorm()) - g.dot(p.x[i].cast<double>()));
}

}  // namespace hydrolink::sph

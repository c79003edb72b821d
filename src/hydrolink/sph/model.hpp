// Immutable parameters of a fluid simulation (the "model" of MuJoCo's model/data split).
#pragma once

#include "hydrolink/sph/kernel.hpp"
#include "hydrolink/sph/types.hpp"

namespace hydrolink::sph {

enum class PressureSolverKind { dfsph, wcsph };

struct FluidModel {
  float particle_radius = 0.0f;         // m; particles sit on a lattice of spacing 2 r
  AnyKernel kernel{CubicKernel(1.0f)};  // support 4 r
  PressureSolverKind solver = PressureSolverKind::dfsph;
  float cfl = 0.4f;
  float min_time_step = 1e-5f, max_time_step = 0.005f;  // s
  float max_density_error = 1e-4f;                      // fraction of rest density, average
  float max_divergence_error = 1e-3f;  // fraction of rest density per time step, average
  int max_iterations = 100;
  float xsph = 0.05f;
  float speed_of_sound = 0.0f;  // m/s, WCSPH
  float tait_exponent = 7.0f;   // WCSPH
  Vec3f gravity{0.0f, 0.0f, -9.81f};

  float diameter() const { return 2.0f * particle_radius; }
  float support() const { return 4.0f * particle_radius; }
  // Fastest speed that the time step bounds can follow: beyond it the run has diverged.
  float speed_limit() const { return cfl * diameter() / min_time_step; }
};

}  // namespace hydrolink::sph

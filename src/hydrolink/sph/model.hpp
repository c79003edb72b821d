// Immutable parameters of a fluid simulation (the "model" of MuJoCo's model/data split): what
// every stage shares, and the world's values for the tables of the solver and the forces, each
// of which reads its own.
#pragma once

#include "hydrolink/parameter.hpp"
#include "hydrolink/sph/air.hpp"
#include "hydrolink/sph/kernel.hpp"
#include "hydrolink/sph/types.hpp"

#include <limits>
#include <string>
#include <string_view>
#include <vector>

namespace hydrolink::sph {

struct FluidModel {
  float particle_radius = 0.0f;         // m; particles sit on a lattice of spacing 2 r
  AnyKernel kernel{CubicKernel(1.0f)};  // support 4 r
  std::string solver = "dfsph";         // a name in pressure_solvers()
  float cfl = 0.4f;
  float min_time_step = 1e-5f, max_time_step = 0.005f;  // s
  Vec3f gravity{0.0f, 0.0f, -9.81f};
  ParameterValues parameters;  // the values a world gives; stages fall back on their defaults
  // Scale of the viscosity's wall term that makes walls no-slip (boundary/wall_friction.hpp);
  // set by driver::build_world from the boundary lattice, used with <wall_friction>no_slip.
  float no_slip_scale = 1.0f;
  // Each fluid's material (particles of phase k are of materials[k]); known before any particle
  // exists, as a fluid may start empty and enter through an emitter. Set by
  // driver::build_world.
  struct Material {
    float rest_density;     // kg/m^3
    float viscosity;           // kinematic, m^2/s
    float boundary_viscosity;  // kinematic, m^2/s, of the viscosity's wall term
    float surface_tension;  // N/m
    float vorticity;        // vortex viscosity nu_t, m^2/s
  };
  std::vector<Material> materials;
  AirModel air;  // <air>; set by driver::build_world

  float diameter() const { return 2.0f * particle_radius; }
  float support() const { return 4.0f * particle_radius; }
  // Fastest speed that the time step bounds can follow: beyond it the run has diverged.
  float speed_limit() const { return cfl * diameter() / min_time_step; }
};

std::vector<std::string_view> pressure_solver_names();  // solvers/registry.hpp
std::vector<std::string_view> kernel_names();

// The parameters of the step itself, before those of its solver and forces.
inline constexpr Parameter kParticleRadius{
    "particle_radius", "m", std::numeric_limits<double>::quiet_NaN(), kPositive,
    "Radius of one fluid particle. It sets the resolution of the whole simulation."};
inline constexpr Parameter kSolver{
    "solver", "", 0, {}, "Pressure solver (see [Pressure solvers](#pressure-solvers)).",
    Parameter::Kind::choice, &pressure_solver_names};
inline constexpr Parameter kKernel{"kernel", "", 0, {},
                                   "SPH smoothing kernel: cubic spline, or Wendland.",
                                   Parameter::Kind::choice, &kernel_names};
inline constexpr Parameter kCfl{
    "cfl", "", 0.4, {0, 1, true, false},
    "Courant number. It limits the time step relative to particle size and speed."};
inline constexpr Parameter kMaxTimeStep{
    "max_time_step", "s", 0.005, kPositive,
    "Upper bound on the time step. Under gravity the step is also held to 0.125 sqrt(2 r / "
    "|g|) (4 ms at r = 5 mm), the bound that keeps a still tank at rest "
    "(docs/reliability.md); summary.json counts the steps each bound set."};
inline constexpr Parameter kMinTimeStep{"min_time_step", "s", 1e-5, kPositive,
                                        "Lower bound on the time step; at most max_time_step."};
inline constexpr Parameter kStepParameters[] = {kParticleRadius, kSolver,       kKernel,
                                                kCfl,            kMaxTimeStep, kMinTimeStep};

// Every parameter the plugin element may give: the step's, then each solver's and each
// force's, a name two stages share listed once.
std::vector<Parameter> plugin_parameters();
// Those a run with the named solver reads.
std::vector<Parameter> parameters_used(std::string_view solver);

// The model of a world: the step's parameters read from `values`, which the model keeps for the
// solver and the forces.
FluidModel make_fluid_model(const ParameterValues &values, const Vec3f &gravity);

}  // namespace hydrolink::sph

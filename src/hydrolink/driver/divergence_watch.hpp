// Checks after every exchange for blow-ups that the time step stage's speed check cannot see
// (that one only trips past cfl * 2 r / min_time_step, hundreds of m/s at the defaults):
//   wall:      a fluid particle deeper than one particle radius inside a static collision;
//   energy:    the fluid's kinetic energy growing faster than gravity, the moving bodies and the
//              emitters can supply (over windows of kEnergyWindow simulated seconds);
//   time step: the step cut to min_time_step for kStuckSteps steps in a row (something moves
//              faster than the step can follow).
// Each throws sph::DivergenceError naming the check, the time and the particle or the amounts.
#pragma once

#include "hydrolink/boundary/sampling.hpp"
#include "hydrolink/driver/build.hpp"

#include <vector>

namespace hydrolink::driver {

class DivergenceWatch {
 public:
  static constexpr double kEnergyWindow = 0.05;  // s
  static constexpr int kStuckSteps = 200;

  explicit DivergenceWatch(const World &world);
  // After each step of `world`; throws sph::DivergenceError.
  void check(const World &world, const sph::StepStats &stats);

 private:
  void check_walls(const World &world) const;
  void check_energy(const World &world, const sph::StepStats &stats);
  void start_energy_window(const World &world);
  void check_time_step(const World &world, const sph::StepStats &stats);

  std::vector<boundary::ShapeDistance> walls_;
  std::vector<Eigen::Isometry3d> to_wall_;  // world frame to each static collision's frame
  double window_start_ = 0.0, window_energy_ = 0.0, window_supply_ = 0.0;
  double noise_ = 0.0;  // J, see check_energy
  int stuck_steps_ = 0;
};

// Kinetic energy of the fluid, J (deterministic sum).
double fluid_kinetic_energy(const sph::FluidParticles &p);

}  // namespace hydrolink::driver

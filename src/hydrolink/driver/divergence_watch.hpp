// Checks after every exchange for blow-ups that the time step stage's speed check cannot see
// (that one only trips past cfl * 2 r / min_time_step, hundreds of m/s at the defaults):
//   wall:      a fluid particle, or a free solid particle, deeper than one particle radius
//              inside a static collision;
//   energy:    the fluid's kinetic energy growing faster than gravity, the moving bodies and the
//              emitters can supply (over windows of kEnergyWindow simulated seconds);
//   energy budget: the fluid's mechanical energy, over the whole run (from the watch's start),
//              exceeding its start by more than the bodies and the forces supplied (a blow-up
//              too slow for the windows: a model that amplifies a large pool's motion);
//   time step: the step cut to min_time_step for kStuckSteps steps in a row (something moves
//              faster than the step can follow).
// Each throws sph::DivergenceError naming the check, the time and the particle or the amounts.
#pragma once

#include "hydrolink/driver/build.hpp"

#include <string>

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
  void check_solid_walls(const World &world) const;
  [[noreturn]] void throw_inside(const World &world, const std::string &what, const Vec3 &x) const;
  struct Energies {
    double kinetic = 0.0, mechanical = 0.0;  // of the fluid, J
    double gravity_power = 0.0;              // on the fluid, W
    double body_work = 0.0;                  // the moving bodies' on the fluid this step, J
    double mass = 0.0;                       // of the fluid, kg
    double wall_work = 0.0;                  // see measure(), J
  };
  static Energies measure(const World &world);
  void check_energy(const World &world, const sph::StepStats &stats, const Energies &now);
  void check_energy_budget(const World &world, const sph::StepStats &stats,
                           const Energies &now);
  void start_energy_window(const World &world, const Energies &now);
  void check_time_step(const World &world, const sph::StepStats &stats);

  double window_start_ = 0.0, window_energy_ = 0.0, window_supply_ = 0.0;
  double noise_ = 0.0;  // J, see check_energy
  // See check_energy_budget: the fluid's mechanical energy at the start, what the emitters,
  // sinks and escape floor moved in and out since, what the bodies and forces supplied, the
  // largest wall work (J), and the most fluid the run has held (kg).
  double budget_start_ = 0.0, budget_flow_ = 0.0, budget_supply_ = 0.0;
  double budget_wall_work_ = 0.0, budget_mass_ = 0.0;
  int stuck_steps_ = 0;
};

}  // namespace hydrolink::driver

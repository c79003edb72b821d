// Shared by the validation tests: loading a test world and running it in process.
#pragma once

#include "hydrolink/driver/build.hpp"
#include "hydrolink/driver/run.hpp"
#include "hydrolink/scene/load_world.hpp"

#include <Eigen/Core>

#include <functional>
#include <string>

namespace hydrolink::testing {

inline scene::WorldConfig test_world(const std::string &name) {
  return scene::load_world(std::string(HYDROLINK_SOURCE_DIR) + "/tests/worlds/" + name);
}

// Runs a world to end_time without writing files, calling observer after every step.
inline driver::RunTotals run_in_memory(driver::World &world, double end_time,
                                       const driver::StepObserver &observer) {
  driver::RunOptions options;
  options.end_time = end_time;
  options.write_frames = false;
  return driver::run(world, options, observer);
}

// The fluid's momentum sum_i m_i v_i (kg m/s) and mass (kg), summed in particle order in double.
inline Eigen::Vector3d fluid_momentum(const sph::FluidParticles &p) {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < p.size(); ++i) sum += double(p.mass[i]) * p.v[i].cast<double>();
  return sum;
}
inline double fluid_mass(const sph::FluidParticles &p) {
  double sum = 0.0;
  for (const float m : p.mass) sum += m;
  return sum;
}

}  // namespace hydrolink::testing

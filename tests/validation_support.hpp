// Shared by the validation tests: loading a test world and running it in process.
#pragma once

#include "hydrolink/driver/build.hpp"
#include "hydrolink/driver/run.hpp"
#include "hydrolink/scene/load_world.hpp"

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

}  // namespace hydrolink::testing

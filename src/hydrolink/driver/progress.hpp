// One status line on a terminal, redrawn at most twice a second: simulated time, real-time
// factor, particles and ETA. Silent when disabled (--quiet, or stderr is not a terminal).
#pragma once

#include <chrono>
#include <cstddef>

namespace hydrolink::driver {

class Progress {
 public:
  Progress(bool enabled, double end_time, std::size_t particles);
  void update(double sim_time, double wall_seconds);
  void finish();
  static bool stderr_is_terminal();

 private:
  bool enabled_;
  double end_time_;
  std::size_t particles_;
  std::chrono::steady_clock::time_point last_{};
  bool drawn_ = false;
};

}  // namespace hydrolink::driver

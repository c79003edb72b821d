// The run loop of `hydrolink run`: steps the world to the end time, writes the frames, the
// frame index and the summary into the output directory.
#pragma once

#include "hydrolink/driver/build.hpp"
#include "hydrolink/io/live_sink.hpp"

#include <array>
#include <atomic>
#include <filesystem>
#include <functional>

namespace hydrolink::driver {

struct RunOptions {
  double end_time = 1.0;  // s
  std::filesystem::path out = "out";
  bool progress = false;
  bool write_frames = true;
  double publish_rate = 0.0;  // gz-transport publications per wall-clock second; 0: off
  io::LiveSink *live = nullptr;  // the live viewer, if any (not owned)
  // Simulated seconds between checkpoints (out/checkpoints/checkpoint_NNNNNN.bin); 0: none.
  double checkpoint_every = 0.0;
  // A checkpoint of this world to continue from instead of t = 0.
  std::filesystem::path resume;
  // Set (e.g. by a signal handler) to stop at the end of the current step: the run then writes
  // its summary ("interrupted": true) and out/checkpoints/interrupted.bin. Null: never.
  const std::atomic<bool> *interrupt = nullptr;
};

struct RunTotals {
  std::size_t steps = 0;
  int frames = 0;
  double sim_time = 0.0;
  double wall_time = 0.0;                                   // s spent stepping (output excluded)
  // s spent writing frames and handing snapshots to the publisher and the live viewer
  double output_time = 0.0;
  double check_time = 0.0;  // s of wall_time spent in the divergence checks
  double density_error_sum = 0.0, density_error_max = 0.0;  // fractions, per-step averages
  long long density_iterations = 0, divergence_iterations = 0, viscosity_iterations = 0;
  // Steps whose density (divergence, implicit viscosity) solve stopped at its iteration cap
  // above its tolerance.
  long long density_unconverged = 0, divergence_unconverged = 0, viscosity_unconverged = 0;
  // Steps whose length each bound of the time step stage decided (sph::TimeStepBound order).
  std::array<long long, sph::kTimeStepBounds> limited_by{};
  bool interrupted = false;
};

// Called after every step; tests use it to record measurements along the way.
using StepObserver = std::function<void(const World &, const sph::StepStats &)>;

// Seconds per stage of the run so far, in step order: the coupling's, the fluid's (see
// sph::Simulation::profile), the divergence checks and the output. All but the output add up
// to wall_time.
std::vector<sph::Profile::Entry> stage_times(const World &world, const RunTotals &totals);

// Throws sph::DivergenceError when the run diverges (the summary is still written).
RunTotals run(World &world, const RunOptions &options, const StepObserver &observer = {});

}  // namespace hydrolink::driver

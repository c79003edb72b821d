// A world stepped under outside control, one exchange at a time: what the Python API drives.
// Steps land on the world's output frame times k / <output><rate>, as `hydrolink run` does, so
// a session that writes a frame at each of those times writes the bytes the command line
// writes. The whole state can be saved to memory and restored, and the world reset to t = 0,
// without parsing the world again.
#pragma once

#include "hydrolink/driver/build.hpp"
#include "hydrolink/driver/divergence_watch.hpp"
#include "hydrolink/io/frame_writer.hpp"

#include <filesystem>
#include <functional>
#include <limits>
#include <memory>
#include <optional>
#include <string>

namespace hydrolink::driver {

class Session {
 public:
  // Throws InputError as `hydrolink run` does for the same file.
  explicit Session(const std::string &world_file);

  const World &world() const { return *world_; }
  // The controllers, whose joint overrides the next step() or advance() applies.
  control::Controllers &controllers() { return world_->controllers; }
  // The particles between steps, for the caller to detach before the next one changes them.
  sph::FluidParticles &particles() { return world_->fluid.particles_between_steps(); }

  // One exchange no longer than max_dt, ending no later than the next output frame time.
  // Throws sph::DivergenceError.
  const sph::StepStats &step(double max_dt = std::numeric_limits<double>::infinity());
  // Steps until `seconds` more have been simulated (the last step shortened to land on it),
  // calling after_step (if any) after each step: an exception from it stops the advance.
  void advance(double seconds, const std::function<void()> &after_step = {});

  // The whole state as bytes (a checkpoint), and back. restore() throws InputError for bytes
  // that are not a state of this world.
  std::string save() const;
  void restore(const std::string &state);
  void reset() { restore(initial_); }

  // Writes the current state as the next frame into `dir` (fluid, bodies, frames.csv and the
  // series, as a run does); a new directory starts at frame 0.
  void write_frame(const std::filesystem::path &dir);

 private:
  const sph::StepStats &step_until(double limit);
  double next_frame_time() const { return next_frame_ / world_->config.output.rate; }

  std::unique_ptr<World> world_;
  std::optional<DivergenceWatch> watch_;
  long next_frame_ = 1;  // index of the next output frame time ahead
  std::string initial_;  // save() at t = 0
  std::filesystem::path frames_dir_;
  std::optional<io::FrameWriter> frames_;
  int frames_written_ = 0;
};

}  // namespace hydrolink::driver

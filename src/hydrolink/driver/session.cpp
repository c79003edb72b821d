#include "hydrolink/driver/session.hpp"

#include "hydrolink/driver/checkpoint.hpp"
#include "hydrolink/driver/snapshot.hpp"
#include "hydrolink/scene/load_world.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace hydrolink::driver {
namespace {

// Steps land on a time within this of it, as in run().
double tolerance(double t) { return 1e-9 * std::max(1.0, std::abs(t)); }

// Joint overrides hold for one step() or advance(), however it ends (a divergence, Ctrl-C).
struct ClearOverridesAtExit {
  control::Controllers &controllers;
  ~ClearOverridesAtExit() { controllers.clear_overrides(); }
};

}  // namespace

Session::Session(const std::string &world_file)
    : world_(build_world(scene::load_world(world_file))) {
  watch_.emplace(*world_);
  initial_ = save();
}

const sph::StepStats &Session::step_until(double limit) {
  World &w = *world_;
  const sph::StepStats &s = w.step(std::min(next_frame_time(), limit) - w.fluid.time());
  watch_->check(w, s);
  if (frames_) frames_->add_exchange(w.exchange.wrenches, s.dt);
  if (w.fluid.time() >= next_frame_time() - tolerance(w.fluid.time())) ++next_frame_;
  return s;
}

const sph::StepStats &Session::step(double max_dt) {
  if (!(max_dt > 0.0)) throw std::invalid_argument("step: max_dt must be positive");
  const ClearOverridesAtExit clear{world_->controllers};
  return step_until(world_->fluid.time() + max_dt);
}

void Session::advance(double seconds, const std::function<void()> &after_step) {
  if (!(seconds >= 0.0 && std::isfinite(seconds)))
    throw std::invalid_argument("advance: seconds must be finite and not negative");
  const ClearOverridesAtExit clear{world_->controllers};
  double target = world_->fluid.time() + seconds;
  while (world_->fluid.time() < target - tolerance(target)) {
    // A target on a frame time, up to rounding, is that frame time: advance(1 / rate) then
    // steps exactly as a run does.
    if (std::abs(target - next_frame_time()) <= tolerance(target)) target = next_frame_time();
    step_until(target);
    if (after_step) after_step();
  }
}

std::string Session::save() const {
  const RunPosition position{static_cast<int>(next_frame_),
                             std::vector<rigid::Wrench>(world_->config.links.size()), 0.0};
  return checkpoint_bytes(*world_, position);
}

void Session::restore(const std::string &state) {
  next_frame_ = restore_checkpoint(state, "the saved state", *world_).frames;
  watch_.emplace(*world_);
}

void Session::write_frame(const std::filesystem::path &dir) {
  if (!frames_ || dir != frames_dir_) {
    frames_.emplace(dir, world_->config);
    frames_dir_ = dir;
    frames_written_ = 0;
  }
  frames_->write(take_snapshot(*world_), frames_written_++);
}

}  // namespace hydrolink::driver

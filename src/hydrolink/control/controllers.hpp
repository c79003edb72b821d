// The controllers of a world: one per hydrolink plugin inside a moving model, each driving that
// model's one-degree-of-freedom joints. The table of known plugins is in controllers.cpp.
#pragma once

#include "hydrolink/control/controller.hpp"
#include "hydrolink/scene/world_config.hpp"

#include <memory>
#include <span>
#include <vector>

namespace hydrolink::control {

class Controllers {
 public:
  // Throws InputError, at the plugin element, for an unknown hydrolink plugin, bad
  // parameters or a second controller on one model.
  explicit Controllers(const scene::WorldConfig &config);

  bool empty() const { return driven_.empty(); }
  // Controller k's (config.controllers[k]) Controller::describe().
  std::string describe(std::size_t k) const { return driven_[k].controller->describe(); }
  // states[j] and out[j] belong to config.joints[j]. Joints no controller drives get effort 0
  // and no setpoint; every effort is bounded by its joint's effort limit.
  void command(double time, std::span<const JointState> states, std::span<JointCommand> out);

 private:
  struct Driven {
    std::unique_ptr<Controller> controller;
    std::vector<std::size_t> joints;  // indices into config.joints
    std::vector<JointState> states;
    std::vector<JointCommand> commands;
  };
  std::vector<Driven> driven_;
  std::vector<double> effort_limits_;
};

}  // namespace hydrolink::control

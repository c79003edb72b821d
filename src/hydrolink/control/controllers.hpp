// The controllers of a world: one per hydrolink plugin inside a moving model, each driving that
// model's one-degree-of-freedom joints. The table of known plugins is in controllers.cpp.
#pragma once

#include "hydrolink/control/controller.hpp"
#include "hydrolink/scene/world_config.hpp"

#include <memory>
#include <optional>
#include <span>
#include <vector>

namespace hydrolink::control {

// A command from outside the world (the Python API) that replaces the controllers' for one
// joint: an effort, or a target position (and rate) tracked by PD gains, by default those
// JointTrajectory derives from the joint's inertia (control/joint_plugin.hpp).
struct JointOverride {
  enum class Kind { kEffort, kTarget } kind = Kind::kEffort;
  double value = 0.0;  // N m or N; rad or m
  double rate = 0.0;   // of a target: rad/s or m/s
  std::optional<PdGains> gains{};
};

class Controllers {
 public:
  // Throws InputError, at the plugin element, for an unknown hydrolink plugin, bad
  // parameters or a second controller on one model.
  explicit Controllers(const scene::WorldConfig &config);

  // No controller and no override: the joints get no effort.
  bool empty() const { return driven_.empty() && overrides_.empty(); }
  // Controller k's (config.controllers[k]) Controller::describe().
  std::string describe(std::size_t k) const { return driven_[k].controller->describe(); }
  // states[j] and out[j] belong to config.joints[j]. Joints no controller drives get effort 0
  // and no setpoint; every effort is bounded by its joint's effort limit.
  void command(double time, std::span<const JointState> states, std::span<JointCommand> out);

  // Overrides for config.joints[joint] until clear_overrides(). Throws std::invalid_argument
  // for a joint without exactly one degree of freedom.
  void set_override(std::size_t joint, const JointOverride &command);
  void clear_overrides() { overrides_.clear(); }

 private:
  struct Driven {
    std::unique_ptr<Controller> controller;
    std::vector<std::size_t> joints;  // indices into config.joints
    std::vector<JointState> states;
    std::vector<JointCommand> commands;
  };
  std::vector<Driven> driven_;
  std::vector<double> effort_limits_;
  std::vector<std::optional<PdGains>> target_gains_;  // per joint; none without one freedom
  std::vector<std::pair<std::size_t, JointOverride>> overrides_;  // in the order they were set
};

}  // namespace hydrolink::control

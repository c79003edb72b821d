// Joint-level control. Before every rigid step the coupling hands each controller the time and
// the state of its model's joints, and applies the efforts it returns, bounded by each joint's
// <limit><effort>. A new controller (a CPG, say) is one file implementing Controller plus one
// line in the table of controllers.cpp. Controllers keep no state between calls, so
// checkpoints save none of theirs; one that does must add its state to driver/checkpoint.
#pragma once

#include "hydrolink/rigid/link_state.hpp"
#include "hydrolink/scene/world_config.hpp"

#include <algorithm>
#include <limits>
#include <span>
#include <string>
#include <vector>

namespace hydrolink::control {

using rigid::JointState;

struct JointCommand {
  double effort = 0.0;  // N m or N
  // What the controller aims at, for joints.csv: a target position for position controllers, a
  // target velocity for velocity controllers.
  double setpoint = std::numeric_limits<double>::quiet_NaN();
};

class Controller {
 public:
  virtual ~Controller() = default;
  // joints[i] and out[i] belong to the model's i-th one-degree-of-freedom joint in SDF order;
  // time is that of the start of the rigid step.
  virtual void command(double time, std::span<const JointState> joints,
                       std::span<JointCommand> out) = 0;
  // What the controller derived from its element (default gains), for `info`; empty: nothing.
  virtual std::string describe() const { return {}; }
};

// What a controller's factory knows of the joints it may drive (its model's one-degree-of-freedom
// joints, in SDF order) and of the rigid step each command is held over.
struct JointInfo {
  std::string name;
  scene::JointAxis axis;  // limits
  double inertia = 0.0;   // kg m^2 or kg, control/joint_inertia.hpp
};
struct ModelJoints {
  std::vector<JointInfo> joints;
  double rigid_step = 0.001;  // s, the world's <max_step_size>
};

// A factor going from 0 at `start` to 1 at start + duration, linearly: the soft start that keeps
// a controller from jerking a robot at t = start.
struct Ramp {
  double start = 0.0, duration = 0.0;  // s
  double value(double t) const {
    if (t <= start) return 0.0;
    return duration <= 0.0 ? 1.0 : std::min(1.0, (t - start) / duration);
  }
  double rate(double t) const {
    return duration > 0.0 && t > start && t < start + duration ? 1.0 / duration : 0.0;
  }
};

// Joint-space PD tracking of a target position and velocity, shared by position controllers.
struct PdGains {
  double kp = 0.0;  // N m / rad
  double kd = 0.0;  // N m s / rad
  double effort(double target, double target_rate, const JointState &s) const {
    return kp * (target - s.position) + kd * (target_rate - s.velocity);
  }
};

}  // namespace hydrolink::control

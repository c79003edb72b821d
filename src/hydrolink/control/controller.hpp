// Joint-level control. Before every rigid step the coupling hands each controller the time and
// the state of its model's joints, and applies the efforts it returns, bounded by each joint's
// <limit><effort>. A new controller (a CPG, say) is one file implementing Controller plus one
// line in the table of controllers.cpp. Controllers keep no state between calls, so
// checkpoints save none of theirs; one that does must add its state to driver/checkpoint.
#pragma once

#include "hydrolink/rigid/link_state.hpp"

#include <limits>
#include <span>

namespace hydrolink::control {

using rigid::JointState;

struct JointCommand {
  double effort = 0.0;  // N m or N
  // What the controller aims at, for joints.csv: a target position for position controllers.
  double setpoint = std::numeric_limits<double>::quiet_NaN();
};

class Controller {
 public:
  virtual ~Controller() = default;
  // joints[i] and out[i] belong to the model's i-th one-degree-of-freedom joint in SDF order;
  // time is that of the start of the rigid step.
  virtual void command(double time, std::span<const JointState> joints,
                       std::span<JointCommand> out) = 0;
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

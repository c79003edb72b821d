// Drives named joints at constant velocities, as a motor with a speed controller does (a stirrer,
// a conveyor, the inner cylinder of a Couette cell): effort = kp (s(t) v - velocity), bounded by
// the joint's effort limit, s(t) the ramp from 0 at <start_time> to 1 at <start_time> +
// <ramp_time>. A proportional loop: under a steady load T the joint runs T / kp slower than v
// (joints.csv holds both), so a load that matters wants a larger <kp> than the default.
#pragma once

#include "hydrolink/control/controller.hpp"
#include "hydrolink/scene/sdf_element.hpp"

#include <memory>
#include <vector>

namespace hydrolink::control {

struct VelocityDrive {
  std::string name;
  int joint;        // index into the model's joints
  double velocity;  // rad/s or m/s, <velocity>
  double kp;        // N m s/rad or N s/m, <kp>; default control/joint_plugin.hpp's
};

class JointVelocity final : public Controller {
 public:
  JointVelocity(const Ramp &ramp, std::vector<VelocityDrive> drives);
  // Joints not driven get no effort.
  void command(double time, std::span<const JointState> joints,
               std::span<JointCommand> out) override;
  std::string describe() const override;  // each joint's velocity and gain

 private:
  Ramp ramp_;  // <start_time> 0 s, <ramp_time> 0.2 s
  std::vector<VelocityDrive> drives_;
};

std::unique_ptr<Controller> make_joint_velocity(const scene::PluginElement &element,
                                                const ModelJoints &model);

}  // namespace hydrolink::control

#include "hydrolink/control/joint_velocity.hpp"

#include "hydrolink/control/joint_plugin.hpp"

#include <fmt/format.h>
#include <cmath>

namespace hydrolink::control {

JointVelocity::JointVelocity(const Ramp &ramp, std::vector<VelocityDrive> drives)
    : ramp_(ramp), drives_(std::move(drives)) {}

void JointVelocity::command(double time, std::span<const JointState> joints,
                            std::span<JointCommand> out) {
  std::fill(out.begin(), out.end(), JointCommand{});
  for (const VelocityDrive &d : drives_) {
    const double target = ramp_.value(time) * d.velocity;
    out[d.joint] = {d.kp * (target - joints[d.joint].velocity), target};
  }
}

std::string JointVelocity::describe() const {
  std::string out;
  for (const VelocityDrive &d : drives_)
    out += fmt::format("{}'{}': velocity {}, kp {}", out.empty() ? "" : "; ", d.name,
                       format_number(d.velocity), format_number(d.kp));
  return out;
}

std::unique_ptr<Controller> make_joint_velocity(const scene::PluginElement &element,
                                                const ModelJoints &model) {
  element.expect_children({"start_time", "ramp_time", "kp"}, {"joint"});
  Ramp ramp{0.0, 0.2};
  if (const auto e = element.child("start_time")) ramp.start = e->to_double(kNonNegative);
  if (const auto e = element.child("ramp_time")) ramp.duration = e->to_double(kNonNegative);
  std::vector<VelocityDrive> drives;
  for (const NamedJoint &n : named_joints(element, model)) {
    n.element.expect_children({"velocity", "kp"});
    const auto v = n.element.child("velocity");
    if (!v) n.element.fail_missing("velocity");
    const JointInfo &joint = model.joints[n.index];
    const double velocity = v->to_double();
    if (std::abs(velocity) > joint.axis.max_velocity)
      v->fail(fmt::format("{} is beyond the velocity limit {} of joint '{}'", velocity,
                          joint.axis.max_velocity, joint.name));
    const double kp = read_gain(element, n, "kp", kPositive)
                          .value_or(default_velocity_gain(joint.inertia, model.rigid_step));
    drives.push_back({joint.name, n.index, velocity, kp});
  }
  return std::make_unique<JointVelocity>(ramp, std::move(drives));
}

}  // namespace hydrolink::control

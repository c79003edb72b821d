#include "hydrolink/control/joint_trajectory.hpp"

#include "hydrolink/control/joint_plugin.hpp"

#include <fmt/format.h>

namespace hydrolink::control {
namespace {

// The <waypoint>time position</waypoint> children of a <joint>: times strictly increasing from
// 0 on, positions within the joint's limits.
Trajectory read_path(const NamedJoint &n, const JointInfo &joint, Interpolation interpolation) {
  std::vector<double> times, positions;
  for (const scene::PluginElement &w : n.element.children("waypoint")) {
    const std::vector<double> v = w.to_numbers("time position");
    if (v[0] < 0.0 || (!times.empty() && v[0] <= times.back()))
      w.fail(fmt::format("time {} must be at least 0 and after the previous waypoint's", v[0]));
    if (v[1] < joint.axis.lower || v[1] > joint.axis.upper)
      w.fail(fmt::format("position {} is outside the limits [{}, {}] of joint '{}'", v[1],
                         joint.axis.lower, joint.axis.upper, joint.name));
    times.push_back(v[0]);
    positions.push_back(v[1]);
  }
  if (times.empty()) n.element.fail_missing("waypoint");
  return Trajectory(std::move(times), std::move(positions), interpolation);
}

}  // namespace

JointTrajectory::JointTrajectory(std::vector<TrajectoryDrive> drives)
    : drives_(std::move(drives)) {}

void JointTrajectory::command(double time, std::span<const JointState> joints,
                              std::span<JointCommand> out) {
  std::fill(out.begin(), out.end(), JointCommand{});
  for (const TrajectoryDrive &d : drives_) {
    const double target = d.path.position(time);
    out[d.joint] = {d.gains.effort(target, d.path.velocity(time), joints[d.joint]), target};
  }
}

std::string JointTrajectory::describe() const {
  std::string out;
  for (const TrajectoryDrive &d : drives_)
    out += fmt::format("{}'{}': kp {}, kd {}", out.empty() ? "" : "; ", d.name,
                       format_number(d.gains.kp), format_number(d.gains.kd));
  return out;
}

std::unique_ptr<Controller> make_joint_trajectory(const scene::PluginElement &element,
                                                  const ModelJoints &model) {
  element.expect_children({"interpolation", "kp", "kd"}, {"joint"});
  Interpolation interpolation = Interpolation::cubic;
  if (const auto e = element.child("interpolation"))
    interpolation = e->to_choice({"linear", "cubic"}) == "linear" ? Interpolation::linear
                                                                  : Interpolation::cubic;
  std::vector<TrajectoryDrive> drives;
  for (const NamedJoint &n : named_joints(element, model)) {
    n.element.expect_children({"kp", "kd"}, {"waypoint"});
    const JointInfo &joint = model.joints[n.index];
    PdGains gains = default_pd_gains(joint.inertia, model.rigid_step);
    gains.kp = read_gain(element, n, "kp", kPositive).value_or(gains.kp);
    gains.kd = read_gain(element, n, "kd", kNonNegative).value_or(gains.kd);
    drives.push_back({joint.name, n.index, read_path(n, joint, interpolation), gains});
  }
  return std::make_unique<JointTrajectory>(std::move(drives));
}

}  // namespace hydrolink::control

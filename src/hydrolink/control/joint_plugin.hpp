// What the plugins that drive joints by name (JointVelocity, JointTrajectory) share: their
// <joint name="..."> children and gains that are safe without tuning.
#pragma once

#include "hydrolink/control/controller.hpp"
#include "hydrolink/scene/sdf_element.hpp"

#include <optional>
#include <string_view>
#include <vector>

namespace hydrolink::control {

// The bandwidth default gains aim at, rad/s: 5 Hz, or 0.1 / h when the rigid step h is too
// coarse for that. An effort held over a step is an explicit feedback; at omega h <= 0.1 it stays
// stable with an inertia ten times below joint_inertia's estimate.
double default_bandwidth(double rigid_step);
// Critically damped at the bandwidth: kp = I omega^2, kd = 2 I omega.
PdGains default_pd_gains(double inertia, double rigid_step);
// A velocity loop with time constant 1 / omega: kp = I omega.
double default_velocity_gain(double inertia, double rigid_step);

struct NamedJoint {
  int index;  // into ModelJoints::joints
  scene::PluginElement element;
};

// The <joint name="..."> children of `plugin`, each naming one of the model's joints once.
// Refuses an unknown name (listing the joints there are), a repeat and a plugin naming none.
std::vector<NamedJoint> named_joints(const scene::PluginElement &plugin, const ModelJoints &model);

// A gain given in the <joint> element, else in the plugin element, else nothing.
std::optional<double> read_gain(const scene::PluginElement &plugin, const NamedJoint &joint,
                                std::string_view name, const Range &range);

}  // namespace hydrolink::control

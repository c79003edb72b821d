#include "hydrolink/control/joint_plugin.hpp"

#include <algorithm>
#include <numbers>
#include <string>

namespace hydrolink::control {

double default_bandwidth(double rigid_step) {
  constexpr double five_hertz = 2.0 * std::numbers::pi * 5.0;
  return std::min(five_hertz, 0.1 / rigid_step);
}

PdGains default_pd_gains(double inertia, double rigid_step) {
  const double omega = default_bandwidth(rigid_step);
  return {inertia * omega * omega, 2.0 * inertia * omega};
}

double default_velocity_gain(double inertia, double rigid_step) {
  return inertia * default_bandwidth(rigid_step);
}

std::vector<NamedJoint> named_joints(const scene::PluginElement &plugin, const ModelJoints &model) {
  std::vector<NamedJoint> out;
  for (const scene::PluginElement &e : plugin.children("joint")) {
    e.expect_attributes({"name"});
    const std::optional<std::string> name = e.attribute("name");
    if (!name) e.fail("needs a name attribute: the joint it drives");
    const auto known = std::find_if(model.joints.begin(), model.joints.end(),
                                    [&](const JointInfo &j) { return j.name == *name; });
    if (known == model.joints.end()) {
      std::string names;
      for (const JointInfo &j : model.joints) names += (names.empty() ? "'" : ", '") + j.name + "'";
      e.fail("the model has no revolute, continuous or prismatic joint '" + *name + "'" +
             (names.empty() ? std::string(" (it has none)") : " (it has " + names + ")"));
    }
    const int index = static_cast<int>(known - model.joints.begin());
    if (std::any_of(out.begin(), out.end(), [&](const NamedJoint &n) { return n.index == index; }))
      e.fail("joint '" + *name + "' is named twice");
    out.push_back({index, e});
  }
  if (out.empty()) plugin.fail_missing("joint");
  return out;
}

std::optional<double> read_gain(const scene::PluginElement &plugin, const NamedJoint &joint,
                                std::string_view name, const Range &range) {
  if (const auto e = joint.element.child(name)) return e->to_double(range);
  if (const auto e = plugin.child(name)) return e->to_double(range);
  return std::nullopt;
}

}  // namespace hydrolink::control

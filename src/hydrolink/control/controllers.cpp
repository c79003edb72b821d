#include "hydrolink/control/controllers.hpp"

#include "hydrolink/control/joint_inertia.hpp"
#include "hydrolink/control/joint_plugin.hpp"
#include "hydrolink/control/joint_trajectory.hpp"
#include "hydrolink/control/joint_velocity.hpp"
#include "hydrolink/control/travelling_wave.hpp"
#include "hydrolink/scene/sdf_element.hpp"

#include <algorithm>
#include <limits>
#include <stdexcept>
#include <string_view>

namespace hydrolink::control {
namespace {

using Factory = std::unique_ptr<Controller> (*)(const scene::PluginElement &, const ModelJoints &);

struct Known {
  std::string_view name;
  Factory make;
};

constexpr Known kKnown[] = {
    {"hydrolink::TravellingWave", make_travelling_wave},
    {"hydrolink::JointVelocity", make_joint_velocity},
    {"hydrolink::JointTrajectory", make_joint_trajectory},
};

Factory factory_of(const scene::ModelPlugin &plugin) {
  for (const Known &k : kKnown)
    if (k.name == plugin.name) return k.make;
  std::string names;
  for (const Known &k : kKnown) names += (names.empty() ? "" : ", ") + std::string(k.name);
  plugin.element->fail("unknown hydrolink plugin '" + plugin.name + "' in model '" + plugin.model +
                       "' (known: " + names + ")");
}

}  // namespace

Controllers::Controllers(const scene::WorldConfig &config) {
  for (std::size_t j = 0; j < config.joints.size(); ++j) {
    effort_limits_.push_back(config.joints[j].effort_limit());
    target_gains_.push_back(config.joints[j].dofs == 1
                                ? std::optional(default_pd_gains(effective_inertia(config, j),
                                                                 config.rigid_step))
                                : std::nullopt);
  }
  std::vector<std::string> models;
  for (const scene::ModelPlugin &plugin : config.controllers) {
    const Factory make = factory_of(plugin);
    if (std::find(models.begin(), models.end(), plugin.model) != models.end())
      plugin.element->fail("model '" + plugin.model + "' already has a controller");
    models.push_back(plugin.model);
    Driven d;
    ModelJoints model{{}, config.rigid_step};
    for (std::size_t j = 0; j < config.joints.size(); ++j)
      if (config.joints[j].model == plugin.model && config.joints[j].dofs == 1) {
        d.joints.push_back(j);
        const scene::Joint &joint = config.joints[j];
        model.joints.push_back({joint.name, joint.axes[0], effective_inertia(config, j)});
      }
    d.controller = make(*plugin.element, model);
    d.states.resize(d.joints.size());
    d.commands.resize(d.joints.size());
    driven_.push_back(std::move(d));
  }
}

void Controllers::command(double time, std::span<const JointState> states,
                          std::span<JointCommand> out) {
  std::fill(out.begin(), out.end(), JointCommand{});
  for (Driven &d : driven_) {
    for (std::size_t i = 0; i < d.joints.size(); ++i) d.states[i] = states[d.joints[i]];
    d.controller->command(time, d.states, d.commands);
    for (std::size_t i = 0; i < d.joints.size(); ++i) {
      const std::size_t j = d.joints[i];
      const double limit = effort_limits_[j];
      out[j] = {std::clamp(d.commands[i].effort, -limit, limit), d.commands[i].setpoint};
    }
  }
  for (const auto &[j, o] : overrides_) {
    const bool target = o.kind == JointOverride::Kind::kTarget;
    const double effort =
        target ? o.gains.value_or(*target_gains_[j]).effort(o.value, o.rate, states[j]) : o.value;
    out[j] = {std::clamp(effort, -effort_limits_[j], effort_limits_[j]),
              target ? o.value : std::numeric_limits<double>::quiet_NaN()};
  }
}

void Controllers::set_override(std::size_t joint, const JointOverride &command) {
  if (joint >= target_gains_.size() || !target_gains_[joint])
    throw std::invalid_argument("only joints with one degree of freedom can be commanded");
  std::erase_if(overrides_, [&](const auto &o) { return o.first == joint; });
  overrides_.emplace_back(joint, command);
}

}  // namespace hydrolink::control

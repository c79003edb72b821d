#include "hydrolink/control/joint_inertia.hpp"

#include <algorithm>
#include <string>
#include <vector>

namespace hydrolink::control {
namespace {

std::string scoped(const std::string &model, const std::string &name) {
  return model + "::" + name;
}

// Scoped names of `root` and the links its joints' children reach, through the model's joints.
std::vector<std::string> subtree(const scene::WorldConfig &config, const std::string &model,
                                 const std::string &root) {
  std::vector<std::string> out{root};
  for (std::size_t k = 0; k < out.size(); ++k)
    for (const scene::Joint &j : config.joints)
      if (j.model == model && scoped(model, j.parent) == out[k] &&
          std::find(out.begin(), out.end(), scoped(model, j.child)) == out.end())
        out.push_back(scoped(model, j.child));
  return out;
}

// Of `links` about the line through `origin` along `axis` (revolute) or their mass (prismatic).
double inertia_of(const std::vector<const scene::Link *> &links, bool prismatic, const Vec3 &origin,
                  const Vec3 &axis) {
  double sum = 0.0;
  for (const scene::Link *l : links) {
    if (prismatic) {
      sum += l->mass;
      continue;
    }
    const Eigen::Matrix3d rotation = l->pose.rotation();
    const Vec3 r = l->pose * l->center_of_mass - origin;
    const Vec3 off_axis = r - r.dot(axis) * axis;
    sum += axis.dot(rotation * l->inertia * rotation.transpose() * axis) +
           l->mass * off_axis.squaredNorm();
  }
  return sum;
}

}  // namespace

double effective_inertia(const scene::WorldConfig &config, std::size_t joint) {
  const scene::Joint &j = config.joints[joint];
  const std::vector<std::string> beyond = subtree(config, j.model, scoped(j.model, j.child));
  std::vector<const scene::Link *> child_side, parent_side;
  const scene::Link *child = nullptr;
  for (const scene::Link &l : config.links) {
    if (l.model != j.model) continue;
    const std::string name = scoped(l.model, l.name);
    const bool is_beyond = std::find(beyond.begin(), beyond.end(), name) != beyond.end();
    (is_beyond ? child_side : parent_side).push_back(&l);
    if (name == beyond.front()) child = &l;
  }
  if (!child) return 0.0;
  const Vec3 origin = child->pose * j.pose_in_child.translation();
  const Vec3 axis = child->pose.rotation() * j.axes[0].xyz;
  const bool prismatic = j.type == "prismatic";
  const double ic = inertia_of(child_side, prismatic, origin, axis);
  // A model held by the world moves only the side the world does not hold.
  if (j.parent == "world") return ic;
  const double ip = inertia_of(parent_side, prismatic, origin, axis);
  for (const scene::Joint &o : config.joints)
    if (&o != &j && o.model == j.model && o.parent == "world") {
      const bool holds_child_side =
          std::find(beyond.begin(), beyond.end(), scoped(o.model, o.child)) != beyond.end();
      return holds_child_side ? ip : ic;
    }
  if (parent_side.empty()) return ic;
  return ic * ip / (ic + ip);
}

}  // namespace hydrolink::control

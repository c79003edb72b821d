#include "hydrolink/rigid/gz/compiled_sdf.hpp"

#include "hydrolink/input_error.hpp"

#include <fmt/format.h>

#include <cmath>
#include <iterator>

namespace hydrolink::rigid::gz {
namespace {

using Out = fmt::memory_buffer;

// Rotations go out as quaternions (SDF 1.9), which round-trip more closely than Euler angles;
// fmt's "{}" writes the shortest text that reads back as the same double.
void write_pose(Out &out, const scene::Pose &pose) {
  const Eigen::Quaterniond q(pose.linear());
  const Vec3 t = pose.translation();
  fmt::format_to(std::back_inserter(out),
                 "<pose rotation_format=\"quat_xyzw\">{} {} {} {} {} {} {}</pose>", t.x(), t.y(),
                 t.z(), q.x(), q.y(), q.z(), q.w());
}

std::string vec(const Vec3 &v) { return fmt::format("{} {} {}", v.x(), v.y(), v.z()); }

// Friction, bounce and bitmask always; the friction direction and slips only where they differ
// from SDF's defaults, so an absent <fdir1> still leaves the direction to the engine.
void write_surface(Out &out, const scene::Surface &s) {
  const scene::Surface defaults;
  auto o = std::back_inserter(out);
  fmt::format_to(o, "<surface><friction><ode><mu>{}</mu><mu2>{}</mu2>", s.mu, s.mu2);
  if (s.fdir1 != defaults.fdir1) fmt::format_to(o, "<fdir1>{}</fdir1>", vec(s.fdir1));
  if (s.slip1 != defaults.slip1) fmt::format_to(o, "<slip1>{}</slip1>", s.slip1);
  if (s.slip2 != defaults.slip2) fmt::format_to(o, "<slip2>{}</slip2>", s.slip2);
  fmt::format_to(o,
                 "</ode></friction><bounce><restitution_coefficient>{}</restitution_coefficient>"
                 "</bounce><contact><collide_bitmask>{}</collide_bitmask></contact></surface>",
                 s.restitution, s.collide_bitmask);
}

struct GeometryText {
  Out &out;
  void operator()(const scene::Box &b) const {
    fmt::format_to(std::back_inserter(out), "<box><size>{}</size></box>", vec(b.size));
  }
  void operator()(const scene::Sphere &s) const {
    fmt::format_to(std::back_inserter(out), "<sphere><radius>{}</radius></sphere>", s.radius);
  }
  void operator()(const scene::Cylinder &c) const {
    fmt::format_to(std::back_inserter(out),
                   "<cylinder><radius>{}</radius><length>{}</length></cylinder>", c.radius,
                   c.length);
  }
  void operator()(const scene::Capsule &c) const {
    fmt::format_to(std::back_inserter(out),
                   "<capsule><radius>{}</radius><length>{}</length></capsule>", c.radius, c.length);
  }
  void operator()(const scene::Ellipsoid &e) const {
    fmt::format_to(std::back_inserter(out), "<ellipsoid><radii>{}</radii></ellipsoid>",
                   vec(e.radii));
  }
  void operator()(const scene::Plane &p) const {
    fmt::format_to(std::back_inserter(out), "<plane><normal>{}</normal></plane>", vec(p.normal));
  }
  void operator()(const scene::Mesh &) const {}
};

void write_collisions(Out &out, const std::vector<scene::Collision> &collisions) {
  std::size_t count = 0;
  for (const scene::Collision &c : collisions) {
    if (std::holds_alternative<scene::Mesh>(c.shape)) continue;
    fmt::format_to(std::back_inserter(out), "<collision name=\"c{}\">", count++);
    write_pose(out, c.pose);
    fmt::format_to(std::back_inserter(out), "<geometry>");
    std::visit(GeometryText{out}, c.shape);
    fmt::format_to(std::back_inserter(out), "</geometry>");
    write_surface(out, c.surface);
    fmt::format_to(std::back_inserter(out), "</collision>");
  }
}

void write_link(Out &out, const scene::Link &l, std::size_t index) {
  auto o = std::back_inserter(out);
  fmt::format_to(o, "<link name=\"{}\">", link_name(index));
  write_pose(out, l.pose);
  const Eigen::Matrix3d &i = l.inertia;
  fmt::format_to(o,
                 "<inertial><pose>{} 0 0 0</pose><mass>{}</mass><inertia><ixx>{}</ixx>"
                 "<ixy>{}</ixy><ixz>{}</ixz><iyy>{}</iyy><iyz>{}</iyz><izz>{}</izz></inertia>"
                 "</inertial>",
                 vec(l.center_of_mass), l.mass, i(0, 0), i(0, 1), i(0, 2), i(1, 1), i(1, 2),
                 i(2, 2));
  write_collisions(out, l.collisions);
  fmt::format_to(o, "</link>");
}

// The axis goes out in the joint frame, where SDF reads an <xyz> without expressed_in.
void write_axis(Out &out, const char *element, const scene::JointAxis &a,
                const scene::Pose &joint_in_child) {
  auto o = std::back_inserter(out);
  fmt::format_to(o, "<{}><xyz>{}</xyz><limit>", element,
                 vec(joint_in_child.linear().transpose() * a.xyz));
  if (std::isfinite(a.lower)) fmt::format_to(o, "<lower>{}</lower>", a.lower);
  if (std::isfinite(a.upper)) fmt::format_to(o, "<upper>{}</upper>", a.upper);
  if (std::isfinite(a.effort)) fmt::format_to(o, "<effort>{}</effort>", a.effort);
  if (std::isfinite(a.max_velocity)) fmt::format_to(o, "<velocity>{}</velocity>", a.max_velocity);
  fmt::format_to(o,
                 "</limit><dynamics><damping>{}</damping><friction>{}</friction>"
                 "<spring_reference>{}</spring_reference><spring_stiffness>{}</spring_stiffness>"
                 "</dynamics></{}>",
                 a.damping, a.friction, a.spring_reference, a.spring_stiffness, element);
}

void write_joint(Out &out, const scene::WorldConfig &config, std::size_t index) {
  const scene::Joint &j = config.joints[index];
  const auto link_of = [&](const std::string &name, const char *role) -> std::string {
    if (name == "world") return name;
    for (std::size_t k = 0; k < config.links.size(); ++k)
      if (config.links[k].model == j.model && config.links[k].name == name) return link_name(k);
    throw InputError(
        fmt::format("{}: joint '{}' of model '{}': its {} '{}' is not a link of the "
                    "model",
                    j.location, j.name, j.model, role, name));
  };
  auto o = std::back_inserter(out);
  fmt::format_to(o, "<joint name=\"{}\" type=\"{}\"><parent>{}</parent><child>{}</child>",
                 joint_name(index), j.type, link_of(j.parent, "parent"), link_of(j.child, "child"));
  write_pose(out, j.pose_in_child);
  const char *axis_names[] = {"axis", "axis2"};
  for (std::size_t a = 0; a < j.axes.size() && a < 2; ++a)
    write_axis(out, axis_names[a], j.axes[a], j.pose_in_child);
  if (j.type == "screw") fmt::format_to(o, "<thread_pitch>{}</thread_pitch>", j.thread_pitch);
  fmt::format_to(o, "</joint>");
}

void write_static_model(Out &out, const std::vector<scene::Collision> &collisions) {
  fmt::format_to(std::back_inserter(out),
                 "<model name=\"{}\"><static>true</static><link name=\"{}\">", kStaticModel,
                 kStaticLink);
  write_collisions(out, collisions);
  fmt::format_to(std::back_inserter(out), "</link></model>");
}

}  // namespace

std::string model_name(std::size_t index) { return fmt::format("m{}", index); }
std::string link_name(std::size_t index) { return fmt::format("l{}", index); }
std::string joint_name(std::size_t index) { return fmt::format("j{}", index); }

std::string compiled_sdf(const scene::WorldConfig &config) {
  Out out;
  fmt::format_to(std::back_inserter(out),
                 "<?xml version=\"1.0\"?><sdf version=\"1.9\"><world name=\"compiled\">"
                 "<gravity>{}</gravity>",
                 vec(config.gravity));
  write_static_model(out, config.static_collisions);
  for (std::size_t m = 0; m < config.models.size(); ++m) {
    const scene::Model &model = config.models[m];
    fmt::format_to(std::back_inserter(out), "<model name=\"{}\"><self_collide>{}</self_collide>",
                   model_name(m), model.self_collide);
    for (std::size_t k = 0; k < config.links.size(); ++k)
      if (config.links[k].model == model.name) write_link(out, config.links[k], k);
    for (std::size_t j = 0; j < config.joints.size(); ++j)
      if (config.joints[j].model == model.name) write_joint(out, config, j);
    fmt::format_to(std::back_inserter(out), "</model>");
  }
  fmt::format_to(std::back_inserter(out), "</world></sdf>");
  return fmt::to_string(out);
}

}  // namespace hydrolink::rigid::gz

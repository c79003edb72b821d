#include "hydrolink/scene/fluid_flow.hpp"

#include "hydrolink/input_error.hpp"
#include "hydrolink/scene/fluid_shape.hpp"

#include <fmt/format.h>

namespace hydrolink::scene {

Emitter read_emitter(const PluginElement &e, double particle_radius) {
  e.expect_attributes({});
  e.expect_children({"pose", "shape", "size", "speed", "start_time", "end_time", "link"});
  Emitter out;
  out.location = e.where();
  out.pose = read_pose(e);
  if (const auto shape = e.child("shape"))
    out.opening = shape->to_choice({"circle", "box"}) == "box" ? Emitter::Opening::box
                                                               : Emitter::Opening::circle;
  const auto size = e.child("size");
  if (!size) e.fail_missing("size");
  const double diameter = 2.0 * particle_radius;
  const Range at_least_a_particle{diameter, kInf, false, false};
  if (out.opening == Emitter::Opening::box) {
    const std::vector<double> wh = size->to_numbers("width height");
    for (double x : wh)
      if (!at_least_a_particle.contains(x))
        size->fail(
            fmt::format("'{}': each side must be at least one particle diameter, "
                        "2 * particle_radius = {} m",
                        size->text(), diameter));
    out.size = {wh[0], wh[1]};
  } else {
    out.size = {size->to_double(), 0.0};
    if (!at_least_a_particle.contains(out.size.x()))
      size->fail(
          fmt::format("the diameter {} m must be at least one particle diameter, "
                      "2 * particle_radius = {} m",
                      size->text(), diameter));
  }
  const auto speed = e.child("speed");
  if (!speed) e.fail_missing("speed");
  out.speed = speed->to_double(kPositive);
  if (const auto t = e.child("start_time")) out.start_time = t->to_double(kNonNegative);
  if (const auto t = e.child("end_time")) {
    out.end_time = t->to_double(kNonNegative);
    if (out.end_time < out.start_time)
      t->fail(fmt::format("{} s is before <start_time> {} s", t->text(), out.start_time));
  }
  if (const auto link = e.child("link")) {
    out.link = link->text();
    out.link_location = link->where();
  }
  return out;
}

Sink read_sink(const PluginElement &s) {
  s.expect_attributes({});
  s.expect_children({"pose", "size"});
  Sink out;
  out.location = s.where();
  out.pose = read_pose(s);
  const auto size = s.child("size");
  if (!size) s.fail_missing("size");
  out.size = size->to_vec3();
  if (!(out.size.array() > 0.0).all())
    size->fail("'" + size->text() +
               "': the box must have a positive size on every axis, or it "
               "takes nothing");
  return out;
}

}  // namespace hydrolink::scene

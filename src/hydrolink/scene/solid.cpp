#include "hydrolink/scene/solid.hpp"

#include "hydrolink/scene/fluid_shape.hpp"

#include <iterator>

namespace hydrolink::scene {
namespace {

SolidAttachment read_attachment(const PluginElement &a) {
  a.expect_attributes({});
  a.expect_children({"link", "pose", "geometry"});
  const auto geometry = a.child("geometry");
  if (!geometry) a.fail_missing("geometry");
  SolidAttachment out{read_pose(a), read_geometry(*geometry), a.where()};
  if (const auto link = a.child("link")) {
    out.link = link->text();
    out.link_location = link->where();
  }
  return out;
}

}  // namespace

SolidConfig read_solid(const PluginElement &s) {
  s.expect_attributes({"name"});
  const std::vector<Parameter> table(std::begin(sph::kSolidParameters),
                                     std::end(sph::kSolidParameters));
  const std::string_view repeatable[] = {"shape", "attach"};
  s.expect_children(names_of(table), repeatable);
  SolidConfig out;
  out.name = required_name(s, "beam");
  out.location = s.where();
  read_parameters(s, table, out.material);
  for (const auto &shape : s.children("shape")) out.shapes.push_back(read_fluid_shape(shape));
  if (out.shapes.empty()) s.fail_missing("shape");
  for (const auto &a : s.children("attach")) out.attachments.push_back(read_attachment(a));
  return out;
}

}  // namespace hydrolink::scene

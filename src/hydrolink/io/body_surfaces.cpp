#include "hydrolink/io/body_surfaces.hpp"

#include "hydrolink/boundary/shape_mesh.hpp"

#include <algorithm>

namespace hydrolink::io {
namespace {

scene::TriangleMesh surface_of(const scene::Shape &shape, const scene::WorldConfig &config) {
  const double edge = 4.0 * config.particle_radius();
  if (const auto *plane = std::get_if<scene::Plane>(&shape)) {
    double reach = 0.0;
    for (const scene::FluidPhase &f : config.fluids)
      for (const scene::Block &b : f.blocks)
        reach = std::max({reach, b.min.cwiseAbs().maxCoeff(), b.max.cwiseAbs().maxCoeff()});
    return boundary::triangulate_plane(*plane, 2.0 * reach);
  }
  return boundary::triangulate(shape, edge);
}

}  // namespace

SurfaceFrame place_surfaces(std::span<const SurfacePart> parts, double time) {
  SurfaceFrame out;
  out.time = time;
  for (const SurfacePart &part : parts) {
    // Each part's indices are shifted past the vertices of the parts before it.
    const auto first = static_cast<std::int32_t>(out.vertices.size());
    for (const Vec3 &v : part.mesh->vertices) out.vertices.push_back((part.pose * v).cast<float>());
    for (const auto &t : part.mesh->triangles) {
      out.triangles.push_back({first + static_cast<std::int32_t>(t[0]),
                               first + static_cast<std::int32_t>(t[1]),
                               first + static_cast<std::int32_t>(t[2])});
      out.body.push_back(part.body);
    }
  }
  return out;
}

BodySurfaces::BodySurfaces(const scene::WorldConfig &config) {
  for (const scene::Collision &c : config.static_collisions)
    surfaces_.push_back({surface_of(c.shape, config), c.pose, -1});
  for (std::size_t k = 0; k < config.links.size(); ++k)
    for (const scene::Collision &c : config.links[k].collisions)
      surfaces_.push_back({surface_of(c.shape, config), c.pose, static_cast<int>(k)});
}

SurfaceFrame BodySurfaces::place(std::span<const rigid::LinkState> links, double time) const {
  std::vector<SurfacePart> parts;
  for (const Surface &s : surfaces_) {
    const scene::Pose pose = s.link < 0 ? s.pose : links[s.link].pose * s.pose;
    parts.push_back({&s.mesh, pose, s.link + 1});
  }
  return place_surfaces(parts, time);
}

}  // namespace hydrolink::io

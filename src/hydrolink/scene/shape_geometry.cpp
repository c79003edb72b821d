#include "hydrolink/scene/shape_geometry.hpp"

#include <stdexcept>

namespace hydrolink::scene {
namespace {

bool positive(double x) { return std::isfinite(x) && x > 0; }
bool positive(const Vec3 &v) { return v.allFinite() && (v.array() > 0).all(); }

std::optional<std::string> error(bool ok, const char *message) {
  return ok ? std::nullopt : std::optional<std::string>(message);
}

std::optional<std::string> check(const Box &b) {
  return error(positive(b.size), "size must be positive on every axis");
}
std::optional<std::string> check(const Sphere &s) {
  return error(positive(s.radius), "radius must be positive");
}
std::optional<std::string> check(const Cylinder &c) {
  return error(positive(c.radius) && positive(c.length), "radius and length must be positive");
}
std::optional<std::string> check(const Capsule &c) {
  return error(positive(c.radius) && std::isfinite(c.length) && c.length >= 0,
               "radius must be positive and length >= 0");
}
std::optional<std::string> check(const Ellipsoid &e) {
  return error(positive(e.radii), "radii must be positive");
}
std::optional<std::string> check(const Plane &p) {
  return error(p.normal.allFinite() && p.normal.norm() > 0, "normal must be a non-zero vector");
}
std::optional<std::string> check(const Mesh &) { return std::nullopt; }  // read_mesh_file checks

// Half extents in the shape's own frame.
Vec3 half_extents(const Box &b) { return 0.5 * b.size; }
Vec3 half_extents(const Sphere &s) { return Vec3::Constant(s.radius); }
Vec3 half_extents(const Cylinder &c) { return {c.radius, c.radius, 0.5 * c.length}; }
Vec3 half_extents(const Capsule &c) { return {c.radius, c.radius, 0.5 * c.length + c.radius}; }
Vec3 half_extents(const Ellipsoid &e) { return e.radii; }
Vec3 half_extents(const Plane &) { throw std::logic_error("a plane has no bounds"); }

Eigen::AlignedBox3d local_bounds(const Mesh &m) {
  Eigen::AlignedBox3d box;
  for (const Vec3 &v : m.surface->vertices) box.extend(v);
  return box;
}
template <class S>
Eigen::AlignedBox3d local_bounds(const S &s) {
  const Vec3 h = half_extents(s);
  return {-h, h};
}

}  // namespace

std::optional<std::string> dimension_error(const Shape &shape) {
  return std::visit([](const auto &s) { return check(s); }, shape);
}

Eigen::AlignedBox3d world_bounds(const Shape &shape, const Pose &pose) {
  const Eigen::AlignedBox3d local =
      std::visit([](const auto &s) { return local_bounds(s); }, shape);
  Eigen::AlignedBox3d out;
  for (int k = 0; k < 8; ++k)
    out.extend(pose * local.corner(static_cast<Eigen::AlignedBox3d::CornerType>(k)));
  return out;
}

}  // namespace hydrolink::scene

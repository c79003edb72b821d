#include "hydrolink/boundary/sampling.hpp"

#include "hydrolink/boundary/wall_offset.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <type_traits>

namespace hydrolink::boundary {
namespace {

constexpr double kPi = std::numbers::pi;

int intervals(double length, double spacing) {
  return std::max(1, static_cast<int>(std::ceil(length / spacing - 1e-9)));
}

// Evenly spread points on the unit sphere (Fibonacci lattice, Gonzalez 2010).
std::vector<Vec3> fibonacci_sphere(int n) {
  std::vector<Vec3> p;
  const double golden = kPi * (3.0 - std::sqrt(5.0));
  for (int i = 0; i < n; ++i) {
    const double z = 1.0 - (2.0 * i + 1.0) / n;
    const double rho = std::sqrt(std::max(0.0, 1.0 - z * z));
    p.emplace_back(rho * std::cos(golden * i), rho * std::sin(golden * i), z);
  }
  return p;
}

int sphere_count(double area, double spacing) {
  return std::max(4, static_cast<int>(std::lround(area / (spacing * spacing))));
}

void add_ring(std::vector<Vec3> &out, double radius, double z, double spacing) {
  const int n = std::max(3, intervals(2.0 * kPi * radius, spacing));
  for (int k = 0; k < n; ++k) {
    const double a = 2.0 * kPi * k / n;
    out.emplace_back(radius * std::cos(a), radius * std::sin(a), z);
  }
}

void add_disk(std::vector<Vec3> &out, double radius, double z, double spacing) {
  const int rings = intervals(radius, spacing);
  out.emplace_back(0.0, 0.0, z);
  for (int k = 1; k < rings; ++k) add_ring(out, radius * k / rings, z, spacing);
}

void add_rings_along_z(std::vector<Vec3> &out, double radius, double length, double spacing) {
  const int nz = intervals(length, spacing);
  for (int k = 0; k <= nz; ++k) add_ring(out, radius, -0.5 * length + length * k / nz, spacing);
}

// A box of zero size along an axis (a wall the erosion collapsed, below) is one sheet there.
std::vector<Vec3> sample(const scene::Box &box, double spacing) {
  std::vector<Vec3> out;
  Eigen::Vector3i n;
  for (int a = 0; a < 3; ++a) n[a] = box.size[a] > 0.0 ? intervals(box.size[a], spacing) : 0;
  const auto at = [&](int a, int i) { return n[a] ? box.size[a] * (double(i) / n[a] - 0.5) : 0.0; };
  for (int i = 0; i <= n.x(); ++i)
    for (int j = 0; j <= n.y(); ++j)
      for (int k = 0; k <= n.z(); ++k) {
        const bool on_surface =
            i == 0 || i == n.x() || j == 0 || j == n.y() || k == 0 || k == n.z();
        if (on_surface) out.emplace_back(at(0, i), at(1, j), at(2, k));
      }
  return out;
}

std::vector<Vec3> sample(const scene::Sphere &s, double spacing) {
  auto p = fibonacci_sphere(sphere_count(4.0 * kPi * s.radius * s.radius, spacing));
  for (auto &q : p) q *= s.radius;
  return p;
}

std::vector<Vec3> sample(const scene::Ellipsoid &e, double spacing) {
  // Knud Thomsen's approximation of the surface area, within about 1 %.
  const double k = 1.6075;
  const double a = std::pow(e.radii.x(), k), b = std::pow(e.radii.y(), k),
               c = std::pow(e.radii.z(), k);
  const double area = 4.0 * kPi * std::pow((a * b + a * c + b * c) / 3.0, 1.0 / k);
  auto p = fibonacci_sphere(sphere_count(area, spacing));
  for (auto &q : p) q = q.cwiseProduct(e.radii);
  return p;
}

std::vector<Vec3> sample(const scene::Cylinder &c, double spacing) {
  std::vector<Vec3> out;
  add_rings_along_z(out, c.radius, c.length, spacing);
  add_disk(out, c.radius, -0.5 * c.length, spacing);
  add_disk(out, c.radius, 0.5 * c.length, spacing);
  return out;
}

std::vector<Vec3> sample(const scene::Capsule &c, double spacing) {
  std::vector<Vec3> out;
  add_rings_along_z(out, c.radius, c.length, spacing);
  for (const Vec3 &q : fibonacci_sphere(sphere_count(4.0 * kPi * c.radius * c.radius, spacing))) {
    if (q.z() == 0.0) continue;  // the equator rings are already there
    out.push_back(c.radius * q + Vec3(0, 0, (q.z() > 0 ? 0.5 : -0.5) * c.length));
  }
  return out;
}

std::vector<Vec3> sample(const scene::Plane &, double) { return {}; }  // see PlaneTiles

std::vector<Vec3> sample(const scene::Mesh &m, double spacing) {
  return sample_mesh_surface(*m.surface, spacing);
}

double distance(const scene::Box &box, const Vec3 &p) {
  const Vec3 q = p.cwiseAbs() - 0.5 * box.size;
  return q.cwiseMax(0.0).norm() + std::min(q.maxCoeff(), 0.0);
}
double distance(const scene::Sphere &s, const Vec3 &p) { return p.norm() - s.radius; }
double distance(const scene::Cylinder &c, const Vec3 &p) {
  const double dr = p.head<2>().norm() - c.radius, dz = std::abs(p.z()) - 0.5 * c.length;
  return std::hypot(std::max(dr, 0.0), std::max(dz, 0.0)) + std::min(std::max(dr, dz), 0.0);
}
double distance(const scene::Capsule &c, const Vec3 &p) {
  const double z = std::clamp(p.z(), -0.5 * c.length, 0.5 * c.length);
  return (p - Vec3(0, 0, z)).norm() - c.radius;
}
double distance(const scene::Ellipsoid &e, const Vec3 &p) {  // Quilez's bound
  const double k0 = p.cwiseQuotient(e.radii).norm();
  const double k1 = p.cwiseQuotient(e.radii.cwiseProduct(e.radii)).norm();
  return k1 > 0.0 ? k0 * (k0 - 1.0) / k1 : -e.radii.minCoeff();
}
double distance(const scene::Plane &plane, const Vec3 &p) { return plane.normal.dot(p); }

double shrink(double x, double by) { return std::max(0.0, x - by); }

// A box left thinner than t along an axis collapses to its mid-plane there: its two layers
// would both lie within the support of the fluid beside either face, which would read heavy
// and be thrown off the wall (docs/reliability.md, "Thin walls"); one sheet holds the fluid as
// one face does.
bool collapses(double x, double t) { return x - 2.0 * t < t; }
// Half the thickness of the thinnest axis that collapses; infinite when none does.
double sheet_depth(const scene::Box &b, double t) {
  double half = std::numeric_limits<double>::infinity();
  for (int a = 0; a < 3; ++a)
    if (collapses(b.size[a], t)) half = std::min(half, 0.5 * b.size[a]);
  return half;
}
// A sheet's edges lie no further inside the box's edges than the sheet lies below its faces:
// the thinnest walls are eroded by half their thickness on every side.
scene::Shape eroded(const scene::Box &b, double t) {
  const double edge = std::min(t, sheet_depth(b, t));
  return scene::Box{
      b.size.unaryExpr([&](double x) { return collapses(x, t) ? 0.0 : x - 2.0 * edge; })};
}
scene::Shape eroded(const scene::Sphere &s, double t) { return scene::Sphere{shrink(s.radius, t)}; }
scene::Shape eroded(const scene::Cylinder &c, double t) {
  return scene::Cylinder{shrink(c.radius, t), shrink(c.length, 2.0 * t)};
}
scene::Shape eroded(const scene::Capsule &c, double t) {
  return scene::Capsule{shrink(c.radius, t), c.length};
}
scene::Shape eroded(const scene::Ellipsoid &e, double t) {
  return scene::Ellipsoid{e.radii.unaryExpr([&](double x) { return shrink(x, t); })};
}
scene::Shape eroded(const scene::Plane &p, double) { return p; }  // moved by the caller
scene::Shape eroded(const scene::Mesh &m, double t) {
  return scene::Mesh{m.file, m.scale,
                     std::make_shared<const scene::TriangleMesh>(erode_mesh(*m.surface, t))};
}

}  // namespace

scene::Shape erode(const scene::Shape &shape, double depth) {
  return std::visit([&](const auto &s) { return eroded(s, depth); }, shape);
}

double sheet_volume_scale(const scene::Shape &shape, double depth, const sph::AnyKernel &kernel,
                          double diameter, double spacing) {
  const auto *box = std::get_if<scene::Box>(&shape);
  if (!box) return 1.0;
  const double half = sheet_depth(*box, depth);
  if (!std::isfinite(half)) return 1.0;
  const double r = 0.5 * diameter;  // the fluid's first layer: r beyond the face
  return layer_weight(kernel, spacing, depth + r) / layer_weight(kernel, spacing, half + r);
}

std::vector<Vec3> sample_surface(const scene::Shape &shape, double spacing) {
  return std::visit([&](const auto &s) { return sample(s, spacing); }, shape);
}

ShapeDistance::ShapeDistance(const scene::Shape &shape) : shape_(&shape) {
  if (const auto *m = std::get_if<scene::Mesh>(&shape))
    mesh_ = std::make_shared<const MeshDistance>(*m->surface);
}

double ShapeDistance::operator()(const Vec3 &p, double max_distance) const {
  return std::visit(
      [&](const auto &s) {
        if constexpr (std::is_same_v<std::decay_t<decltype(s)>, scene::Mesh>)
          return (*mesh_)(p, max_distance);
        else
          return distance(s, p);
      },
      *shape_);
}

double signed_distance(const scene::Shape &shape, const Vec3 &p) { return ShapeDistance(shape)(p); }

}  // namespace hydrolink::boundary

// Triangulation of collision shapes. Boxes are grids on their faces. Round shapes share one
// construction: a lattice on the diamond |u| + |v| <= 1 (an octahedron's upper half seen from
// above) mapped onto a cap, a hemisphere or a disk, above and below a cylindrical band. The
// diamond's rim maps to a ring of 4n points, which is what lets the caps and the band share
// vertices and the surface close.
#include "hydrolink/boundary/shape_mesh.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <map>
#include <stdexcept>
#include <vector>

namespace hydrolink::boundary {
namespace {

using scene::TriangleMesh;

// Lattice counts above this are far over any triangle budget; capping them keeps the
// conversion to int defined for any edge length.
constexpr double kMaxIntervals = 1 << 20;

// The 1e-9 keeps a length that is a whole number of spacings from gaining an interval.
int intervals(double length, double spacing, int at_least) {
  return std::max(at_least,
                  static_cast<int>(std::min(std::ceil(length / spacing - 1e-9), kMaxIntervals)));
}

std::uint32_t add_vertex(TriangleMesh &mesh, const Vec3 &p) {
  mesh.vertices.push_back(p);
  return static_cast<std::uint32_t>(mesh.vertices.size() - 1);
}

// Corners counter-clockwise seen from outside.
void add_quad(TriangleMesh &mesh, std::uint32_t a, std::uint32_t b, std::uint32_t c,
              std::uint32_t d) {
  mesh.triangles.push_back({a, b, c});
  mesh.triangles.push_back({a, c, d});
}

// Raises the edge length by 10 % steps until the mesh fits the budget.
template <class ResolutionOf>
auto within_budget(double max_edge, ResolutionOf resolution_of) {
  auto r = resolution_of(max_edge);
  while (r.triangles() > kMaxShapeTriangles) r = resolution_of(max_edge *= 1.1);
  return r;
}

// --- Box ---

struct BoxResolution {
  std::array<int, 3> n;  // intervals along x, y, z
  long triangles() const {
    return 4L * (long{n[0]} * n[1] + long{n[1]} * n[2] + long{n[2]} * n[0]);
  }
};

// Cells of side max_edge / sqrt 2 keep their diagonals within max_edge.
BoxResolution box_resolution(const Vec3 &size, double max_edge) {
  const double spacing = max_edge / std::sqrt(2.0);
  BoxResolution r;
  for (int a = 0; a < 3; ++a) r.n[a] = intervals(size[a], spacing, 1);
  return r;
}

// Lattice points are shared by the faces that meet at them, so the surface closes.
TriangleMesh box_mesh(const Vec3 &size, const std::array<int, 3> &n) {
  TriangleMesh mesh;
  std::map<std::array<int, 3>, std::uint32_t> index;
  auto vertex = [&](const std::array<int, 3> &ijk) {
    const auto [it, added] = index.try_emplace(ijk, 0);
    if (added) {
      Vec3 p;
      for (int a = 0; a < 3; ++a) p[a] = size[a] * (double(ijk[a]) / n[a] - 0.5);
      it->second = add_vertex(mesh, p);
    }
    return it->second;
  };
  for (int a = 0; a < 3; ++a) {
    const int b = (a + 1) % 3, c = (a + 2) % 3;  // e_b x e_c = e_a
    for (const int side : {0, n[a]})
      for (int i = 0; i < n[b]; ++i)
        for (int j = 0; j < n[c]; ++j) {
          std::array<std::array<int, 3>, 4> q;  // counter-clockwise seen from +e_a
          for (int k = 0; k < 4; ++k) {
            q[k][a] = side;
            q[k][b] = i + (k == 1 || k == 2);
            q[k][c] = j + (k >= 2);
          }
          if (side == 0) std::swap(q[1], q[3]);  // the face at -e_a looks the other way
          add_quad(mesh, vertex(q[0]), vertex(q[1]), vertex(q[2]), vertex(q[3]));
        }
  }
  return mesh;
}

// --- Round shapes ---

// A point of the unit cap above the diamond point (u, v): x, y and height above the rim.
using CapProfile = Vec3 (*)(double u, double v);

// The octahedron face through (u, v, 1 - |u| - |v|) projected onto the unit sphere.
Vec3 hemisphere(double u, double v) {
  return Vec3(u, v, 1.0 - std::abs(u) - std::abs(v)).normalized();
}

// The diamond stretched radially onto the unit disk.
Vec3 disk(double u, double v) {
  const double r = std::hypot(u, v);
  const double scale = r > 0.0 ? (std::abs(u) + std::abs(v)) / r : 0.0;
  return {u * scale, v * scale, 0.0};
}

struct RoundResolution {
  int n;   // diamond lattice intervals along a half-axis: the ring has 4n points
  int nz;  // band intervals; 0: no band, the caps share the ring
  long triangles() const { return 8L * n * (long{n} + nz); }
};

// On the unit hemisphere the longest edge is sqrt 6 / n (lattice edges sqrt 2 / n, stretched by
// up to sqrt 3 at the octant centres); on the disk it is 2 / n. The band's rings are spaced so
// that its diagonals stay within max_edge.
RoundResolution round_resolution(double radius, double length, double max_edge) {
  RoundResolution r;
  r.n = intervals(std::sqrt(6.0) * radius, max_edge, 3);
  const double ring_chord = 2.0 * radius * std::sin(1.0 / r.n);  // angular steps <= 2 / n
  const double dz = std::sqrt(max_edge * max_edge - ring_chord * ring_chord);
  r.nz = length > 0.0 ? intervals(length, dz, 1) : 0;
  return r;
}

// The lattice point p turned by q quarter turns about the origin.
std::array<int, 2> turned(std::array<int, 2> p, int q) {
  for (int t = 0; t < q; ++t) p = {-p[1], p[0]};
  return p;
}

// Lattice point m of the diamond's rim, counter-clockwise from (n, 0).
std::array<int, 2> rim_point(int n, int m) { return turned({n - m % n, m % n}, m / n); }

// Rings from z = +length/2 down to -length/2 (one ring when there is no band), joined by
// quads.
std::vector<std::vector<std::uint32_t>> add_band(TriangleMesh &mesh, double radius, double length,
                                                 const RoundResolution &res) {
  std::vector<std::vector<std::uint32_t>> rings(res.nz + 1);
  for (int k = 0; k <= res.nz; ++k) {
    const double z = res.nz > 0 ? 0.5 * length - length * k / res.nz : 0.0;
    for (int m = 0; m < 4 * res.n; ++m) {
      const auto [i, j] = rim_point(res.n, m);
      const Vec3 dir = Vec3(i, j, 0).normalized();
      rings[k].push_back(add_vertex(mesh, radius * dir + Vec3(0, 0, z)));
    }
  }
  const int count = 4 * res.n;
  for (int k = 0; k < res.nz; ++k)
    for (int m = 0; m < count; ++m) {
      const int next = (m + 1) % count;
      add_quad(mesh, rings[k + 1][m], rings[k + 1][next], rings[k][next], rings[k][m]);
    }
  return rings;
}

// Vertex indices of the diamond's lattice points |i| + |j| <= n.
class DiamondLattice {
 public:
  explicit DiamondLattice(int n) : n_(n), index_((2 * n + 1) * (2 * n + 1)) {}
  std::uint32_t &at(int i, int j) { return index_[(i + n_) * (2 * n_ + 1) + (j + n_)]; }
  std::uint32_t &at(const std::array<int, 2> &p) { return at(p[0], p[1]); }

 private:
  int n_;
  std::vector<std::uint32_t> index_;
};

// The cap's vertices: the rim's, and new ones inside it at height z0 + up * radius * profile.
DiamondLattice cap_vertices(TriangleMesh &mesh, const std::vector<std::uint32_t> &rim, int n,
                            double radius, double z0, double up, CapProfile profile) {
  DiamondLattice lattice(n);
  for (int m = 0; m < 4 * n; ++m) lattice.at(rim_point(n, m)) = rim[m];
  for (int i = -n; i <= n; ++i)
    for (int j = -n; j <= n; ++j) {
      if (std::abs(i) + std::abs(j) >= n) continue;
      const Vec3 p = profile(double(i) / n, double(j) / n);
      lattice.at(i, j) =
          add_vertex(mesh, Vec3(radius * p.x(), radius * p.y(), z0 + up * radius * p.z()));
    }
  return lattice;
}

// The cap on `rim` at height z0, bulging towards `up` (+1 or -1). The diamond's four quarters
// are one triangulated quarter turned, which keeps their triangles counter-clockwise.
void add_cap(TriangleMesh &mesh, const std::vector<std::uint32_t> &rim, int n, double radius,
             double z0, double up, CapProfile profile) {
  DiamondLattice lattice = cap_vertices(mesh, rim, n, radius, z0, up, profile);
  auto add = [&](int q, std::array<int, 2> x, std::array<int, 2> y, std::array<int, 2> z) {
    const std::uint32_t a = lattice.at(turned(x, q)), b = lattice.at(turned(y, q)),
                        c = lattice.at(turned(z, q));
    // Seen from below, the mirrored cap turns the other way.
    mesh.triangles.push_back(up > 0 ? std::array{a, b, c} : std::array{a, c, b});
  };
  for (int q = 0; q < 4; ++q)
    for (int a = 0; a < n; ++a)
      for (int b = 0; a + b < n; ++b) {
        add(q, {a, b}, {a + 1, b}, {a, b + 1});
        if (a + b < n - 1) add(q, {a + 1, b}, {a + 1, b + 1}, {a, b + 1});
      }
}

// A cylindrical band of `length` along z closed by two caps.
TriangleMesh round_mesh(double radius, double length, CapProfile profile,
                        const RoundResolution &res) {
  TriangleMesh mesh;
  const auto rings = add_band(mesh, radius, length, res);
  add_cap(mesh, rings.front(), res.n, radius, 0.5 * length, +1.0, profile);
  add_cap(mesh, rings.back(), res.n, radius, -0.5 * length, -1.0, profile);
  return mesh;
}

TriangleMesh round_shape(double radius, double length, CapProfile profile, double max_edge) {
  const auto res =
      within_budget(max_edge, [&](double h) { return round_resolution(radius, length, h); });
  return round_mesh(radius, length, profile, res);
}

// --- One function per shape ---

TriangleMesh mesh_of(const scene::Box &box, double max_edge) {
  const auto res = within_budget(max_edge, [&](double h) { return box_resolution(box.size, h); });
  return box_mesh(box.size, res.n);
}

TriangleMesh mesh_of(const scene::Sphere &s, double max_edge) {
  return round_shape(s.radius, 0.0, hemisphere, max_edge);
}

TriangleMesh mesh_of(const scene::Cylinder &c, double max_edge) {
  return round_shape(c.radius, c.length, disk, max_edge);
}

TriangleMesh mesh_of(const scene::Capsule &c, double max_edge) {
  return round_shape(c.radius, c.length, hemisphere, max_edge);
}

// The unit sphere stretched along its axes: edges grow by at most the largest radius, and
// positive scalings keep the orientation.
TriangleMesh mesh_of(const scene::Ellipsoid &e, double max_edge) {
  const double largest = e.radii.maxCoeff();
  const auto res =
      within_budget(max_edge, [&](double h) { return round_resolution(largest, 0.0, h); });
  TriangleMesh mesh = round_mesh(1.0, 0.0, hemisphere, res);
  for (Vec3 &v : mesh.vertices) v = v.cwiseProduct(e.radii);
  return mesh;
}

TriangleMesh mesh_of(const scene::Mesh &m, double) { return *m.surface; }

TriangleMesh mesh_of(const scene::Plane &, double) {
  throw std::invalid_argument("triangulate: a plane is infinite; use triangulate_plane");
}

}  // namespace

TriangleMesh triangulate(const scene::Shape &shape, double max_edge) {
  if (!(max_edge > 0.0)) throw std::invalid_argument("triangulate: max_edge must be positive");
  return std::visit([&](const auto &s) { return mesh_of(s, max_edge); }, shape);
}

TriangleMesh triangulate_plane(const scene::Plane &plane, double half_size) {
  const Vec3 &n = plane.normal;
  const Vec3 t1 = n.unitOrthogonal(), t2 = n.cross(t1);  // t1 x t2 = n
  TriangleMesh mesh;
  for (const auto [a, b] :
       std::array<std::array<double, 2>, 4>{{{-1, -1}, {1, -1}, {1, 1}, {-1, 1}}})
    mesh.vertices.push_back(half_size * (a * t1 + b * t2));
  add_quad(mesh, 0, 1, 2, 3);
  return mesh;
}

}  // namespace hydrolink::boundary

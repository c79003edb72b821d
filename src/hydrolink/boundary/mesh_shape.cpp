// Sampling, erosion and signed distances of triangle meshes; mesh_shape.hpp names the methods.
#include "hydrolink/boundary/mesh_shape.hpp"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <unordered_map>
#include <utility>

namespace hydrolink::boundary {
namespace {

using Index = std::uint32_t;
using MeshTriangle = std::array<Index, 3>;

constexpr double kMaxErosionMove = 4.0;  // in depths, see erode_mesh()
// Directions in which a vertex's planes differ by less than about 2 degrees count as flat:
// solving along them is ill-conditioned and would push the vertex sideways, not inward.
constexpr double kFlatEigenvalue = 1e-3;
// The traversal stack holds at most one node per level plus one, and median splits keep the
// hierarchy at most 33 levels deep for 32-bit triangle counts.
constexpr int kMaxDepth = 64;
constexpr std::uint32_t kLeafSize = 4;

int intervals(double length, double spacing) {
  return std::max(1, static_cast<int>(std::ceil(length / spacing - 1e-9)));
}

// Unit normal of a counter-clockwise triangle; zero if it has no area.
Vec3 face_normal(const Vec3 &a, const Vec3 &b, const Vec3 &c) {
  return (b - a).cross(c - a).normalized();
}

// Calls f(vertex, angle, face normal) for each corner of each triangle.
template <class F>
void for_each_corner(const scene::TriangleMesh &mesh, F &&f) {
  for (const MeshTriangle &t : mesh.triangles) {
    const Vec3 n = face_normal(mesh.vertices[t[0]], mesh.vertices[t[1]], mesh.vertices[t[2]]);
    for (int k = 0; k < 3; ++k) {
      const Vec3 &p = mesh.vertices[t[k]];
      const Vec3 u = mesh.vertices[t[(k + 1) % 3]] - p, v = mesh.vertices[t[(k + 2) % 3]] - p;
      f(t[k], std::atan2(u.cross(v).norm(), u.dot(v)), n);
    }
  }
}

// Angle-weighted vertex normals (Thuermer and Wuethrich 1998): unlike area or plain averages,
// they do not depend on how a flat region is split into triangles.
std::vector<Vec3> vertex_normals(const scene::TriangleMesh &mesh) {
  std::vector<Vec3> normals(mesh.vertices.size(), Vec3::Zero());
  for_each_corner(mesh, [&](Index v, double angle, const Vec3 &n) { normals[v] += angle * n; });
  for (Vec3 &n : normals) n.normalize();
  return normals;
}

std::uint64_t edge_key(Index a, Index b) {
  const auto [lo, hi] = std::minmax(a, b);
  return (static_cast<std::uint64_t>(lo) << 32) | hi;
}

std::vector<std::uint64_t> unique_edges(const scene::TriangleMesh &mesh) {
  std::vector<std::uint64_t> edges;
  for (const MeshTriangle &t : mesh.triangles)
    for (int k = 0; k < 3; ++k) edges.push_back(edge_key(t[k], t[(k + 1) % 3]));
  std::sort(edges.begin(), edges.end());
  edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
  return edges;
}

// Edge pseudonormals: the sum of the normals of the triangles on each edge.
std::unordered_map<std::uint64_t, Vec3> edge_normals(const scene::TriangleMesh &mesh) {
  std::unordered_map<std::uint64_t, Vec3> normals;
  for (const MeshTriangle &t : mesh.triangles) {
    const Vec3 n = face_normal(mesh.vertices[t[0]], mesh.vertices[t[1]], mesh.vertices[t[2]]);
    for (int k = 0; k < 3; ++k)
      normals.try_emplace(edge_key(t[k], t[(k + 1) % 3]), Vec3::Zero()).first->second += n;
  }
  return normals;
}

// The points strictly between a and b, at most `spacing` apart.
void add_segment_interior(std::vector<Vec3> &out, const Vec3 &a, const Vec3 &b, double spacing) {
  const int n = intervals((b - a).norm(), spacing);
  for (int j = 1; j < n; ++j) out.push_back(a + (b - a) * (static_cast<double>(j) / n));
}

// Rows parallel to the longest edge, which keeps slivers from crowding their rows; the points
// on the triangle's edges are left to add_segment_interior, once per edge.
void add_triangle_interior(std::vector<Vec3> &out, std::array<Vec3, 3> v, double spacing) {
  const Vec3 lengths((v[1] - v[0]).norm(), (v[2] - v[1]).norm(), (v[0] - v[2]).norm());
  int longest;
  lengths.maxCoeff(&longest);
  std::rotate(v.begin(), v.begin() + longest, v.end());
  const Vec3 &a = v[0], &b = v[1], &c = v[2];
  if (lengths[longest] == 0.0) return;  // all three corners coincide
  const double height = (b - a).cross(c - a).norm() / (b - a).norm();
  const int rows = intervals(height, spacing);
  for (int r = 1; r < rows; ++r) {
    const double t = static_cast<double>(r) / rows;
    add_segment_interior(out, a + t * (c - a), b + t * (c - b), spacing);
  }
}

// Points kept at least `min_distance` apart: a hash grid of min_distance cells, where only the
// 27 cells around a point can hold one closer to it.
class SpacedPoints {
 public:
  explicit SpacedPoints(double min_distance) : min_distance_(min_distance) {}

  void add_if_apart(const Vec3 &p) {
    const Cell c = cell(p);
    for (int i = -1; i <= 1; ++i)
      for (int j = -1; j <= 1; ++j)
        for (int k = -1; k <= 1; ++k)
          if (const auto it = cells_.find(key(c + Cell(i, j, k))); it != cells_.end())
            for (const Index q : it->second)
              if ((points_[q] - p).squaredNorm() < min_distance_ * min_distance_) return;
    cells_[key(c)].push_back(static_cast<Index>(points_.size()));
    points_.push_back(p);
  }

  std::vector<Vec3> take() { return std::move(points_); }

 private:
  using Cell = Eigen::Array<std::int64_t, 3, 1>;
  Cell cell(const Vec3 &p) const {
    return (p.array() / min_distance_).floor().cast<std::int64_t>();
  }
  // 21 bits per axis, wrapped: cells that alias only add candidates, which are all checked.
  static std::int64_t key(const Cell &c) {
    constexpr std::int64_t m = (1 << 21) - 1;
    return ((c.x() & m) << 42) | ((c.y() & m) << 21) | (c.z() & m);
  }

  double min_distance_;
  std::vector<Vec3> points_;
  std::unordered_map<std::int64_t, std::vector<Index>> cells_;
};

// Least-squares solution of n_f . d = -depth over the planes summed into m = sum w n n^T and
// b = sum w n, ignoring the directions kFlatEigenvalue calls flat.
Vec3 plane_offset(const Eigen::Matrix3d &m, const Vec3 &b, double depth) {
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(m);
  const Vec3 &lambda = eigen.eigenvalues();  // ascending
  Vec3 d = Vec3::Zero();
  for (int i = 0; i < 3; ++i) {
    if (!(lambda[i] > kFlatEigenvalue * lambda[2])) continue;
    const Vec3 u = eigen.eigenvectors().col(i);
    d -= depth * u.dot(b) / lambda[i] * u;
  }
  const double limit = kMaxErosionMove * std::abs(depth);
  return d.norm() > limit ? (limit / d.norm() * d).eval() : d;
}

}  // namespace

std::vector<Vec3> sample_mesh_surface(const scene::TriangleMesh &mesh, double spacing) {
  std::vector<Vec3> candidates = mesh.vertices;
  for (const std::uint64_t e : unique_edges(mesh))
    add_segment_interior(candidates, mesh.vertices[e >> 32], mesh.vertices[e & 0xffffffffu],
                         spacing);
  for (const MeshTriangle &t : mesh.triangles)
    add_triangle_interior(candidates,
                          {mesh.vertices[t[0]], mesh.vertices[t[1]], mesh.vertices[t[2]]}, spacing);
  // Half a spacing keeps every edge's points (ceil makes their intervals longer than that) and
  // drops the near-duplicates where rows meet edges and where triangles are small.
  SpacedPoints kept(0.5 * spacing);
  for (const Vec3 &p : candidates) kept.add_if_apart(p);
  return kept.take();
}

scene::TriangleMesh erode_mesh(const scene::TriangleMesh &mesh, double depth) {
  std::vector<Eigen::Matrix3d> m(mesh.vertices.size(), Eigen::Matrix3d::Zero());
  std::vector<Vec3> b(mesh.vertices.size(), Vec3::Zero());
  for_each_corner(mesh, [&](Index v, double angle, const Vec3 &n) {
    m[v] += angle * n * n.transpose();
    b[v] += angle * n;
  });
  scene::TriangleMesh out = mesh;
  for (std::size_t v = 0; v < out.vertices.size(); ++v)
    out.vertices[v] += plane_offset(m[v], b[v], depth);
  return out;
}

MeshDistance::MeshDistance(const scene::TriangleMesh &mesh) {
  const std::vector<Vec3> corner_normals = vertex_normals(mesh);
  const auto edges = edge_normals(mesh);
  for (const MeshTriangle &t : mesh.triangles) {
    Triangle tri;
    for (int k = 0; k < 3; ++k) tri.corner[k] = mesh.vertices[t[k]];
    tri.face_normal = face_normal(tri.corner[0], tri.corner[1], tri.corner[2]);
    // A triangle without area adds no surface: its points lie on its neighbours' edges.
    if (tri.face_normal.squaredNorm() == 0.0) continue;
    for (int k = 0; k < 3; ++k) {
      tri.corner_normal[k] = corner_normals[t[k]];
      tri.edge_normal[k] = edges.at(edge_key(t[k], t[(k + 1) % 3]));
    }
    triangles_.push_back(tri);
  }
  if (triangles_.empty())
    throw std::invalid_argument("MeshDistance: the mesh has no triangle with an area");
  build(0, static_cast<std::uint32_t>(triangles_.size()));
}

// Median split along the longest axis of the triangles' centres.
std::uint32_t MeshDistance::build(std::uint32_t begin, std::uint32_t end) {
  const auto centre = [](const Triangle &t) { return t.corner[0] + t.corner[1] + t.corner[2]; };
  Eigen::AlignedBox3d box, centres;
  for (std::uint32_t i = begin; i < end; ++i) {
    for (const Vec3 &c : triangles_[i].corner) box.extend(c);
    centres.extend(centre(triangles_[i]));
  }
  const auto index = static_cast<std::uint32_t>(nodes_.size());
  nodes_.push_back({box, begin, end, 0});
  if (end - begin <= kLeafSize) return index;
  int axis;
  centres.sizes().maxCoeff(&axis);
  const std::uint32_t middle = begin + (end - begin) / 2;
  std::nth_element(
      triangles_.begin() + begin, triangles_.begin() + middle, triangles_.begin() + end,
      [&](const Triangle &a, const Triangle &b) { return centre(a)[axis] < centre(b)[axis]; });
  build(begin, middle);  // the next node
  const std::uint32_t right = build(middle, end);
  nodes_[index].right = right;
  return index;
}

// Closest point on one triangle (Ericson, Real-Time Collision Detection, 5.1.5): the region of
// p tells which feature, corner, edge or face, holds it, and so which pseudonormal applies.
void MeshDistance::visit(const Triangle &t, const Vec3 &p, Closest &best) const {
  const Vec3 &a = t.corner[0], &b = t.corner[1], &c = t.corner[2];
  const Vec3 ab = b - a, ac = c - a, ap = p - a, bp = p - b, cp = p - c;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap), d3 = ab.dot(bp), d4 = ac.dot(bp);
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  const double va = d3 * d6 - d5 * d4, vb = d5 * d2 - d1 * d6, vc = d1 * d4 - d3 * d2;
  Vec3 q;
  const Vec3 *n;
  if (d1 <= 0 && d2 <= 0) {
    q = a, n = &t.corner_normal[0];
  } else if (d3 >= 0 && d4 <= d3) {
    q = b, n = &t.corner_normal[1];
  } else if (vc <= 0 && d1 >= 0 && d3 <= 0) {
    q = a + d1 / (d1 - d3) * ab, n = &t.edge_normal[0];
  } else if (d6 >= 0 && d5 <= d6) {
    q = c, n = &t.corner_normal[2];
  } else if (vb <= 0 && d2 >= 0 && d6 <= 0) {
    q = a + d2 / (d2 - d6) * ac, n = &t.edge_normal[2];
  } else if (va <= 0 && d4 - d3 >= 0 && d5 - d6 >= 0) {
    q = b + (d4 - d3) / ((d4 - d3) + (d5 - d6)) * (c - b), n = &t.edge_normal[1];
  } else {
    q = a + (vb * ab + vc * ac) / (va + vb + vc), n = &t.face_normal;
  }
  const double squared = (p - q).squaredNorm();
  if (squared < best.squared_distance) best = {squared, q, *n};
}

// Depth-first, nearer child first, skipping boxes farther than the closest triangle so far.
MeshDistance::Closest MeshDistance::closest(const Vec3 &p) const {
  Closest best{std::numeric_limits<double>::infinity(), Vec3::Zero(), Vec3::Zero()};
  std::uint32_t stack[kMaxDepth];
  int size = 0;
  stack[size++] = 0;
  while (size > 0) {
    const std::uint32_t i = stack[--size];
    const Node &node = nodes_[i];
    if (node.box.squaredExteriorDistance(p) >= best.squared_distance) continue;
    if (node.right == 0) {
      for (std::uint32_t k = node.begin; k < node.end; ++k) visit(triangles_[k], p, best);
      continue;
    }
    const bool left_nearer = nodes_[i + 1].box.squaredExteriorDistance(p) <=
                             nodes_[node.right].box.squaredExteriorDistance(p);
    stack[size++] = left_nearer ? node.right : i + 1;
    stack[size++] = left_nearer ? i + 1 : node.right;
  }
  return best;
}

double MeshDistance::operator()(const Vec3 &p, double max_distance) const {
  const double outside = bounding_box().exteriorDistance(p);
  if (outside >= max_distance) return outside;
  const Closest best = closest(p);
  const double d = std::sqrt(best.squared_distance);
  return (p - best.point).dot(best.normal) < 0.0 ? -d : d;
}

}  // namespace hydrolink::boundary

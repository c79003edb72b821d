// Triangle surfaces of collision shapes (boundary/shape_mesh) measured against the analytic
// shapes: closed and consistently oriented, outward, volumes, edge lengths; and the body
// surface file (io/bodies_vtk) parsed back byte by byte.
#include "hydrolink/boundary/sampling.hpp"
#include "hydrolink/boundary/shape_mesh.hpp"
#include "hydrolink/io/bodies_vtk.hpp"
#include "hydrolink/io/body_surfaces.hpp"
#include "hydrolink/io/vtk_read.hpp"

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <limits>
#include <map>
#include <numbers>
#include <vector>

namespace hydrolink {
namespace {

using scene::TriangleMesh;
constexpr double kPi = std::numbers::pi;

Vec3 corner(const TriangleMesh &m, const std::array<std::uint32_t, 3> &t, int k) {
  return m.vertices[t[k]];
}

// Divergence theorem: the sum of signed tetrahedra from the origin, positive when the
// triangles face outwards.
double enclosed_volume(const TriangleMesh &m) {
  double v = 0.0;
  for (const auto &t : m.triangles)
    v += corner(m, t, 0).dot(corner(m, t, 1).cross(corner(m, t, 2))) / 6.0;
  return v;
}

double area(const TriangleMesh &m) {
  double a = 0.0;
  for (const auto &t : m.triangles)
    a += 0.5 * (corner(m, t, 1) - corner(m, t, 0)).cross(corner(m, t, 2) - corner(m, t, 0)).norm();
  return a;
}

double longest_edge(const TriangleMesh &m) {
  double longest = 0.0;
  for (const auto &t : m.triangles)
    for (int k = 0; k < 3; ++k)
      longest = std::max(longest, (corner(m, t, k) - corner(m, t, (k + 1) % 3)).norm());
  return longest;
}

double smallest_angle_degrees(const TriangleMesh &m) {
  double smallest = 180.0;
  for (const auto &t : m.triangles)
    for (int k = 0; k < 3; ++k) {
      const Vec3 u = (corner(m, t, (k + 1) % 3) - corner(m, t, k)).normalized();
      const Vec3 w = (corner(m, t, (k + 2) % 3) - corner(m, t, k)).normalized();
      smallest = std::min(smallest, std::acos(std::clamp(u.dot(w), -1.0, 1.0)) * 180.0 / kPi);
    }
  return smallest;
}

// Closed and consistently oriented: every directed edge occurs once, and so does its reverse
// (the neighbour across it runs the other way). Returns the edges that break this.
int open_or_misoriented_edges(const TriangleMesh &m) {
  std::map<std::pair<std::uint32_t, std::uint32_t>, int> directed;
  for (const auto &t : m.triangles)
    for (int k = 0; k < 3; ++k) ++directed[{t[k], t[(k + 1) % 3]}];
  int bad = 0;
  for (const auto &[edge, count] : directed) {
    const auto reverse = directed.find({edge.second, edge.first});
    if (count != 1 || reverse == directed.end() || reverse->second != 1) ++bad;
  }
  return bad;
}

std::size_t unused_vertices(const TriangleMesh &m) {
  std::vector<bool> used(m.vertices.size(), false);
  for (const auto &t : m.triangles)
    for (const std::uint32_t i : t) used.at(i) = true;
  return std::count(used.begin(), used.end(), false);
}

double farthest_from_surface(const scene::Shape &shape, const TriangleMesh &m) {
  double d = 0.0;
  for (const Vec3 &v : m.vertices) d = std::max(d, std::abs(boundary::signed_distance(shape, v)));
  return d;
}

struct Expected {
  double volume;
  // Smallest radius of curvature of the surface (infinite: flat faces only).
  double curvature_radius = std::numeric_limits<double>::infinity();
};

// A triangle with edges <= h inscribed in a surface of curvature radius >= rho lies at most
// rho - sqrt(rho^2 - h^2 / 3) inside it (its circumradius is <= h / sqrt 3, or the deepest
// point is on an edge, shallower). The shapes are convex and the vertices on the surface, so
// the mesh is inside and, to first order in the depth, misses at most its area times it.
double volume_tolerance(const TriangleMesh &m, double h, const Expected &e) {
  const double rho = e.curvature_radius;
  const double depth = std::isinf(rho) ? 0.0 : rho - std::sqrt(rho * rho - h * h / 3.0);
  return area(m) * depth + 1e-12 * e.volume;
}

void expect_closed_surface(const char *name, const scene::Shape &shape, double h,
                           const Expected &e) {
  SCOPED_TRACE(name);
  const TriangleMesh m = boundary::triangulate(shape, h);
  const double volume = enclosed_volume(m), tolerance = volume_tolerance(m, h, e);
  std::cout << fmt::format(
      "{}: {} vertices, {} triangles; volume {:.6g} (analytic {:.6g}, error {:.3g} %, allowed "
      "{:.3g} %); longest edge {:.4g} (max_edge {:.4g}); smallest angle {:.1f} deg; farthest "
      "vertex from the surface {:.2g}\n",
      name, m.vertices.size(), m.triangles.size(), volume, e.volume,
      100 * (volume - e.volume) / e.volume, 100 * tolerance / e.volume, longest_edge(m), h,
      smallest_angle_degrees(m), farthest_from_surface(shape, m));
  EXPECT_EQ(open_or_misoriented_edges(m), 0);
  EXPECT_EQ(unused_vertices(m), 0u);
  EXPECT_GT(volume, 0.0);                     // outward
  EXPECT_LE(volume, e.volume * (1 + 1e-12));  // inscribed
  EXPECT_NEAR(volume, e.volume, tolerance);
  EXPECT_LE(longest_edge(m), h * (1 + 1e-12));
  EXPECT_GT(smallest_angle_degrees(m), 20.0);  // no slivers
  EXPECT_LT(farthest_from_surface(shape, m), 1e-12);
  EXPECT_LE(m.triangles.size(), boundary::kMaxShapeTriangles);
}

TEST(ShapeMesh, Box) {
  expect_closed_surface("box", scene::Box{Vec3(0.4, 0.3, 0.2)}, 0.05, {0.4 * 0.3 * 0.2});
}

TEST(ShapeMesh, Sphere) {
  const double r = 0.25;
  expect_closed_surface("sphere", scene::Sphere{r}, 0.025, {4.0 / 3.0 * kPi * r * r * r, r});
}

TEST(ShapeMesh, Cylinder) {
  const double r = 0.1, l = 0.5;
  expect_closed_surface("cylinder", scene::Cylinder{r, l}, 0.02, {kPi * r * r * l, r});
}

TEST(ShapeMesh, Capsule) {
  const double r = 0.1, l = 0.3;
  expect_closed_surface("capsule", scene::Capsule{r, l}, 0.02,
                        {kPi * r * r * l + 4.0 / 3.0 * kPi * r * r * r, r});
}

TEST(ShapeMesh, Ellipsoid) {
  const Vec3 radii(0.3, 0.2, 0.15);
  // The tightest curvature, at the ends of the longest axis: (shortest radius)^2 / longest.
  expect_closed_surface("ellipsoid", scene::Ellipsoid{radii}, 0.02,
                        {4.0 / 3.0 * kPi * radii.prod(), 0.15 * 0.15 / 0.3});
}

// Edges far below the size: the edge length grows until the budget holds, and the surface
// stays closed.
TEST(ShapeMesh, FineEdgesAreClampedToTheTriangleBudget) {
  const std::vector<std::pair<const char *, scene::Shape>> shapes{
      {"box", scene::Box{Vec3(10, 10, 10)}}, {"needle box", scene::Box{Vec3(10, 0.001, 0.001)}},
      {"sphere", scene::Sphere{1.0}},        {"needle cylinder", scene::Cylinder{0.001, 10.0}},
      {"capsule", scene::Capsule{0.5, 2.0}}, {"ellipsoid", scene::Ellipsoid{Vec3(1.0, 0.5, 0.2)}}};
  for (const auto &[name, shape] : shapes)
    for (const double h : {1e-4, 1e-300}) {
      SCOPED_TRACE(name);
      const TriangleMesh m = boundary::triangulate(shape, h);
      std::cout << fmt::format("{} at max_edge {:g}: {} triangles, longest edge {:.3g}\n", name, h,
                               m.triangles.size(), longest_edge(m));
      EXPECT_LE(m.triangles.size(), boundary::kMaxShapeTriangles);
      EXPECT_GT(m.triangles.size(), boundary::kMaxShapeTriangles / 2);  // not coarser than need be
      EXPECT_EQ(open_or_misoriented_edges(m), 0);
    }
}

TEST(ShapeMesh, CoarseCirclesKeepTwelveSegments) {
  const double r = 0.1, l = 0.2;
  const TriangleMesh m = boundary::triangulate(scene::Cylinder{r, l}, 10.0);
  int rim = 0;
  for (const Vec3 &v : m.vertices)
    rim += std::abs(v.z() - 0.5 * l) < 1e-12 && std::abs(v.head<2>().norm() - r) < 1e-12;
  std::cout << "cylinder at max_edge 10: " << rim << " points on the top rim, "
            << m.triangles.size() << " triangles, volume " << enclosed_volume(m) / (kPi * r * r * l)
            << " of the analytic\n";
  EXPECT_EQ(rim, 12);
  EXPECT_EQ(open_or_misoriented_edges(m), 0);
}

TEST(ShapeMesh, PlaneIsASquareFacingItsNormal) {
  const scene::Plane plane{Vec3(0, 0.6, 0.8)};
  const TriangleMesh m = boundary::triangulate_plane(plane, 2.0);
  ASSERT_EQ(m.triangles.size(), 2u);
  for (const auto &t : m.triangles) {
    const Vec3 n = (corner(m, t, 1) - corner(m, t, 0)).cross(corner(m, t, 2) - corner(m, t, 0));
    EXPECT_NEAR((n.normalized() - plane.normal).norm(), 0.0, 1e-12);
  }
  for (const Vec3 &v : m.vertices) {
    EXPECT_NEAR(v.dot(plane.normal), 0.0, 1e-12);
    EXPECT_NEAR(v.norm(), 2.0 * std::sqrt(2.0), 1e-12);
  }
  EXPECT_NEAR(area(m), 16.0, 1e-12);
  std::cout << "plane: area " << area(m) << " for side 4\n";
}

TEST(ShapeMesh, RejectsPlanesAndNonPositiveEdges) {
  EXPECT_THROW(boundary::triangulate(scene::Plane{Vec3(0, 0, 1)}, 0.1), std::invalid_argument);
  EXPECT_THROW(boundary::triangulate(scene::Sphere{1.0}, 0.0), std::invalid_argument);
  EXPECT_THROW(boundary::triangulate(scene::Sphere{1.0}, std::nan("")), std::invalid_argument);
}

TEST(BodiesVtk, TwoPartsReadBackInWorldCoordinates) {
  namespace fs = std::filesystem;
  const fs::path file =
      fs::temp_directory_path() / ("hydrolink_bodies_" + std::to_string(getpid()) + ".vtk");
  const TriangleMesh box = boundary::triangulate(scene::Box{Vec3(0.4, 0.3, 0.2)}, 0.1);
  const TriangleMesh ball = boundary::triangulate(scene::Sphere{0.1}, 0.05);
  scene::Pose ball_pose = scene::Pose::Identity();
  ball_pose.translate(Vec3(1.0, -2.0, 0.5))
      .rotate(Eigen::AngleAxisd(0.7, Vec3(1, 2, 3).normalized()));
  const std::vector<io::SurfacePart> parts{{&box, scene::Pose::Identity(), 0},
                                           {&ball, ball_pose, 7}};
  io::write_bodies_vtk(file, io::place_surfaces(parts, 1.25));

  const io::SurfaceFrame read = io::read_bodies_vtk(file);
  EXPECT_EQ(read.time, 1.25);
  const std::size_t nv = box.vertices.size() + ball.vertices.size();
  const std::size_t nt = box.triangles.size() + ball.triangles.size();
  ASSERT_EQ(read.vertices.size(), nv);
  ASSERT_EQ(read.triangles.size(), nt);
  ASSERT_EQ(read.body.size(), nt);

  // The ball's fifth vertex, moved by its pose; floats are exact to about 1e-7 relative.
  const std::size_t k = box.vertices.size() + 4;
  const Vec3 vertex = read.vertices[k].cast<double>();
  const Vec3 expected = ball_pose * ball.vertices[4];
  std::cout << fmt::format(
      "{} points, {} triangles; ball vertex 4 read ({:.7g}, {:.7g}, {:.7g}), "
      "expected ({:.7g}, {:.7g}, {:.7g})\n",
      nv, nt, vertex.x(), vertex.y(), vertex.z(), expected.x(), expected.y(), expected.z());
  EXPECT_LT((vertex - expected).norm(), 1e-6);
  EXPECT_EQ(read.vertices[0].x(), static_cast<float>(box.vertices[0].x()));
  // The ball's first triangle, numbered after the box's vertices.
  for (int c = 0; c < 3; ++c)
    EXPECT_EQ(read.triangles[box.triangles.size()][c],
              static_cast<std::int32_t>(box.vertices.size() + ball.triangles[0][c]));
  const std::vector<std::int32_t> &bodies = read.body;
  EXPECT_EQ(std::count(bodies.begin(), bodies.end(), 0), std::ptrdiff_t(box.triangles.size()));
  EXPECT_EQ(std::count(bodies.begin(), bodies.end(), 7), std::ptrdiff_t(ball.triangles.size()));
  EXPECT_EQ(bodies.back(), 7);
  fs::remove(file);
}

}  // namespace
}  // namespace hydrolink

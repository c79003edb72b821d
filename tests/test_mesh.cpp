// Mesh collision shapes: reading STL, OBJ and COLLADA files into checked, outward-facing
// triangle meshes (tests/meshes/, written by generate.py there), and the boundary operations
// on them: surface sampling, erosion and signed distances.
#include "hydrolink/boundary/mesh_shape.hpp"
#include "hydrolink/boundary/sampling.hpp"
#include "hydrolink/input_error.hpp"
#include "hydrolink/scene/mesh_file.hpp"

#include <gtest/gtest.h>
#include <ignition/common/Mesh.hh>

#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <map>
#include <numbers>
#include <random>
#include <string>

namespace hydrolink {
namespace {

using boundary::MeshDistance;
using scene::TriangleMesh;

std::string mesh_path(const std::string &name) {
  return std::string(HYDROLINK_SOURCE_DIR) + "/tests/meshes/" + name;
}

TriangleMesh read(const std::string &name, const Vec3 &scale = Vec3::Ones()) {
  return *scene::read_mesh_file(mesh_path(name), scale);
}

Vec3 corner(const TriangleMesh &m, const std::array<std::uint32_t, 3> &t, int k) {
  return m.vertices[t[k]];
}

double volume(const TriangleMesh &m) {  // divergence theorem
  double six_volume = 0.0;
  for (const auto &t : m.triangles)
    six_volume += corner(m, t, 0).dot(corner(m, t, 1).cross(corner(m, t, 2)));
  return six_volume / 6.0;
}

double area(const TriangleMesh &m) {
  double twice = 0.0;
  for (const auto &t : m.triangles)
    twice += (corner(m, t, 1) - corner(m, t, 0)).cross(corner(m, t, 2) - corner(m, t, 0)).norm();
  return 0.5 * twice;
}

// Triangles of a mesh centred on the origin whose normals point away from it.
int outward_triangles(const TriangleMesh &m) {
  int n = 0;
  for (const auto &t : m.triangles) {
    const Vec3 a = corner(m, t, 0), b = corner(m, t, 1), c = corner(m, t, 2);
    n += (b - a).cross(c - a).dot(a + b + c) > 0.0;
  }
  return n;
}

// Van Oosterom and Strackee's solid angle, summed: the generalized winding number, an
// independent inside test (1 inside, 0 outside).
double winding_number(const TriangleMesh &m, const Vec3 &p) {
  double w = 0.0;
  for (const auto &t : m.triangles) {
    const Vec3 a = corner(m, t, 0) - p, b = corner(m, t, 1) - p, c = corner(m, t, 2) - p;
    const double la = a.norm(), lb = b.norm(), lc = c.norm();
    w += 2.0 * std::atan2(a.dot(b.cross(c)),
                          la * lb * lc + a.dot(b) * lc + b.dot(c) * la + c.dot(a) * lb);
  }
  return w / (4.0 * std::numbers::pi);
}

// The unit cube with every face split into n x n squares of two triangles each.
TriangleMesh subdivided_cube(int n) {
  TriangleMesh m;
  std::map<std::array<int, 3>, std::uint32_t> index;
  const auto vertex = [&](std::array<int, 3> g) {
    const auto [it, added] = index.try_emplace(g, static_cast<std::uint32_t>(m.vertices.size()));
    if (added) m.vertices.push_back(Vec3(g[0], g[1], g[2]) / n - Vec3::Constant(0.5));
    return it->second;
  };
  for (int a = 0; a < 3; ++a)
    for (const int side : {0, n}) {
      const int u = (a + 1) % 3, v = (a + 2) % 3;  // e_u x e_v = e_a
      for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) {
          std::array<std::uint32_t, 4> q;
          for (int k = 0; k < 4; ++k) {
            std::array<int, 3> g;
            g[a] = side, g[u] = i + (k == 1 || k == 2), g[v] = j + (k >= 2);
            q[k] = vertex(g);
          }
          if (side == n) {
            m.triangles.push_back({q[0], q[1], q[2]});
            m.triangles.push_back({q[0], q[2], q[3]});
          } else {
            m.triangles.push_back({q[0], q[2], q[1]});
            m.triangles.push_back({q[0], q[3], q[2]});
          }
        }
    }
  return m;
}

// n points uniformly distributed over the surface.
std::vector<Vec3> random_surface_points(const TriangleMesh &m, int n, unsigned seed) {
  std::vector<double> areas;
  for (const auto &t : m.triangles)
    areas.push_back(
        (corner(m, t, 1) - corner(m, t, 0)).cross(corner(m, t, 2) - corner(m, t, 0)).norm());
  std::discrete_distribution<std::size_t> pick(areas.begin(), areas.end());
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::mt19937 rng(seed);
  std::vector<Vec3> points;
  for (int k = 0; k < n; ++k) {
    const auto &t = m.triangles[pick(rng)];
    double r = u(rng), s = u(rng);
    if (r + s > 1.0) r = 1.0 - r, s = 1.0 - s;  // folded back into the triangle
    points.push_back(corner(m, t, 0) + r * (corner(m, t, 1) - corner(m, t, 0)) +
                     s * (corner(m, t, 2) - corner(m, t, 0)));
  }
  return points;
}

double nearest(const std::vector<Vec3> &points, const Vec3 &p, std::size_t skip = SIZE_MAX) {
  double best = INFINITY;
  for (std::size_t j = 0; j < points.size(); ++j)
    if (j != skip) best = std::min(best, (points[j] - p).norm());
  return best;
}

std::string error_of(const std::string &path, const Vec3 &scale = Vec3::Ones()) {
  try {
    scene::read_mesh_file(path, scale);
  } catch (const InputError &e) {
    return e.what();
  }
  return "no error";
}

TEST(MeshFile, CubeFilesWeldIntoEightVertices) {
  for (const char *name : {"cube.stl", "cube_binary.stl", "cube.obj"}) {
    const TriangleMesh m = read(name);
    std::printf("  %s: %zu vertices, %zu triangles, volume %.15g, %d outward\n", name,
                m.vertices.size(), m.triangles.size(), volume(m), outward_triangles(m));
    EXPECT_EQ(m.vertices.size(), 8u) << name;
    EXPECT_EQ(m.triangles.size(), 12u) << name;
    EXPECT_NEAR(volume(m), 1.0, 1e-9) << name;
    EXPECT_EQ(outward_triangles(m), 12) << name;
  }
}

TEST(MeshFile, ScaleAppliesPerAxis) {
  const TriangleMesh m = read("cube_binary.stl", Vec3(2.0, 3.0, 0.5));
  Eigen::AlignedBox3d box;
  for (const Vec3 &v : m.vertices) box.extend(v);
  std::printf("  scale 2 3 0.5: volume %.15g, box %g %g %g\n", volume(m), box.sizes().x(),
              box.sizes().y(), box.sizes().z());
  EXPECT_NEAR(volume(m), 3.0, 1e-9);
  EXPECT_TRUE(box.sizes().isApprox(Vec3(2.0, 3.0, 0.5), 1e-12));
}

TEST(MeshFile, NegativeScaleIsTurnedOutward) {
  const TriangleMesh m = read("cube.obj", Vec3(-1.0, 2.0, 1.0));
  std::printf("  scale -1 2 1: volume %.15g, %d of %zu triangles outward\n", volume(m),
              outward_triangles(m), m.triangles.size());
  EXPECT_NEAR(volume(m), 2.0, 1e-9);
  EXPECT_EQ(outward_triangles(m), 12);
}

TEST(MeshFile, ColladaLPrism) {
  const TriangleMesh m = read("l_prism.dae");
  std::printf("  l_prism.dae: %zu vertices, %zu triangles, volume %.15g\n", m.vertices.size(),
              m.triangles.size(), volume(m));
  EXPECT_EQ(m.vertices.size(), 12u);
  EXPECT_EQ(m.triangles.size(), 20u);
  EXPECT_NEAR(volume(m), 3.0, 1e-9);
}

TEST(MeshFile, CommonMeshIsCachedByNormalisedPath) {
  const auto &a = scene::load_common_mesh(mesh_path("cube.stl"));
  const auto &b = scene::load_common_mesh(mesh_path("../meshes/cube.stl"));
  std::printf("  %u submesh(es), %u vertices as loaded; same object: %s\n", a.SubMeshCount(),
              a.VertexCount(), &a == &b ? "yes" : "no");
  EXPECT_EQ(&a, &b);
  EXPECT_EQ(a.VertexCount(), 36u);  // unwelded: three per triangle
}

TEST(MeshFile, ErrorsSayWhatIsWrong) {
  const std::string cmake = std::string(HYDROLINK_SOURCE_DIR) + "/tests/CMakeLists.txt";
  const struct {
    std::string path;
    Vec3 scale;
    std::string expected;
  } cases[] = {
      {mesh_path("missing.stl"), Vec3::Ones(), "no mesh file at this path"},
      {cmake, Vec3::Ones(), "unsupported mesh format '.txt'"},
      {mesh_path("not_a_mesh.stl"), Vec3::Ones(), "no triangles"},
      {mesh_path("open_box.stl"), Vec3::Ones(), "not closed (watertight): 4 edges"},
      {mesh_path("flipped_top.stl"), Vec3::Ones(), "consistently oriented"},
      {mesh_path("cube.stl"), Vec3(1.0, 0.0, 1.0), "non-zero on every axis"},
  };
  for (const auto &c : cases) {
    const std::string message = error_of(c.path, c.scale);
    std::printf("  %s\n", message.c_str());
    EXPECT_EQ(message.rfind(c.path + ": ", 0), 0u) << message;
    EXPECT_NE(message.find(c.expected), std::string::npos) << message;
  }
}

// Nearest-neighbour distances within [0.5, 1.5] spacing, every sample on the surface, and
// every surface point within a spacing of a sample.
void expect_even_samples(const std::string &what, const TriangleMesh &m, double spacing) {
  const std::vector<Vec3> samples = boundary::sample_mesh_surface(m, spacing);
  const MeshDistance distance(m);
  double lo = INFINITY, hi = 0.0, off = 0.0, gap = 0.0;
  for (std::size_t i = 0; i < samples.size(); ++i) {
    const double d = nearest(samples, samples[i], i);
    lo = std::min(lo, d), hi = std::max(hi, d);
    off = std::max(off, std::abs(distance(samples[i])));
  }
  for (const Vec3 &p : random_surface_points(m, 2000, 7)) gap = std::max(gap, nearest(samples, p));
  std::printf(
      "  %s, spacing %g: %zu samples (%.2f per spacing^2), nearest neighbour %.3f .. %.3f "
      "spacing, farthest from the surface %.1e, surface farthest from a sample %.3f spacing\n",
      what.c_str(), spacing, samples.size(), samples.size() * spacing * spacing / area(m),
      lo / spacing, hi / spacing, off, gap / spacing);
  EXPECT_GE(lo, 0.5 * spacing);
  EXPECT_LE(hi, 1.5 * spacing);
  EXPECT_LT(off, 1e-9);
  EXPECT_LE(gap, spacing);
}

TEST(MeshShape, SamplesAreEvenAndOnTheSurface) {
  expect_even_samples("cube", read("cube.stl"), 0.1);
  expect_even_samples("cube", read("cube.stl"), 0.07);
  expect_even_samples("L prism", read("l_prism.dae"), 0.13);
  expect_even_samples("stretched cube", read("cube.stl", Vec3(3.0, 0.2, 1.0)), 0.05);
  expect_even_samples("cube of 19200 triangles", subdivided_cube(40), 0.1);
}

TEST(MeshShape, ErodedCubeIsASmallerCube) {
  const double t = 0.1;
  const TriangleMesh m = boundary::erode_mesh(read("cube.stl"), t);
  double worst = 0.0;
  for (const Vec3 &v : m.vertices)
    worst = std::max(worst, (v.cwiseAbs().array() - 0.4).abs().maxCoeff());
  std::printf("  eroded by %g: volume %.15g, vertices off the side-0.8 cube by %.1e\n", t,
              volume(m), worst);
  EXPECT_LT(worst, 1e-12);
  EXPECT_NEAR(volume(m), 0.8 * 0.8 * 0.8, 1e-9);
  EXPECT_NEAR(MeshDistance(m)(Vec3::Zero()), -0.4, 1e-12);
}

TEST(MeshShape, ErodedLPrismKeepsItsShapeAtTheConcaveEdge) {
  const double t = 0.1;
  const TriangleMesh original = read("l_prism.dae");
  const TriangleMesh m = boundary::erode_mesh(original, t);
  double worst = 0.0;
  for (std::size_t i = 0; i < m.vertices.size(); ++i) {
    // Offset face by face: coordinate 0 becomes t, 1 and 2 lose t.
    const Vec3 expected =
        original.vertices[i].unaryExpr([&](double x) { return x == 0.0 ? t : x - t; });
    worst = std::max(worst, (m.vertices[i] - expected).norm());
  }
  std::printf("  eroded by %g: vertices off the exact offset by %.1e, volume %.15g\n", t, worst,
              volume(m));
  EXPECT_LT(worst, 1e-12);
  EXPECT_NEAR(volume(m), (1.8 * 0.8 + 0.8 * 1.0) * 0.8, 1e-9);
}

TEST(MeshShape, SignedDistanceOfTheCube) {
  const MeshDistance distance(read("cube.stl"));
  const struct {
    Vec3 p;
    double expected;
  } known[] = {
      {{0, 0, 0}, -0.5},
      {{2, 0, 0}, 1.5},
      {{0.2, -0.3, 0.7}, 0.2},
      {{0.6, 0.6, 0}, std::sqrt(0.02)},     // near an edge, outside
      {{0.49, 0.49, 0}, -0.01},             // near an edge, inside
      {{0.6, -0.6, 0.6}, std::sqrt(0.03)},  // near a corner, outside
      {{-0.45, -0.48, -0.49}, -0.01},       // near a corner, inside
      {{0.1, 0.1, 0.5 - 1e-9}, -1e-9},      // under a face diagonal, a mesh edge
      {{0.5 + 1e-9, 0.25, 0.25}, 1e-9},
  };
  for (const auto &k : known) {
    const double d = distance(k.p);
    std::printf("  (%g, %g, %g): %.12g (expected %.12g)\n", k.p.x(), k.p.y(), k.p.z(), d,
                k.expected);
    EXPECT_NEAR(d, k.expected, 1e-12);
  }
  // Against the exact box distance, everywhere and within 1e-6 of edges and corners.
  const scene::Shape box = scene::Box{Vec3::Ones()};
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0), tiny(-1e-6, 1e-6);
  double worst = 0.0;
  int wrong_sign = 0;
  for (int k = 0; k < 30000; ++k) {
    Vec3 p(u(rng), u(rng), u(rng));
    if (k % 3 == 1)
      p.head<2>() = p.head<2>().cwiseSign() * 0.5 + Vec3(tiny(rng), tiny(rng), 0).head<2>();
    if (k % 3 == 2) p = p.cwiseSign() * 0.5 + Vec3(tiny(rng), tiny(rng), tiny(rng));
    const double d = distance(p), exact = boundary::signed_distance(box, p);
    worst = std::max(worst, std::abs(d - exact));
    wrong_sign += std::abs(exact) > 1e-12 && (d < 0) != (exact < 0);
  }
  std::printf("  30000 points (2/3 near edges and corners): largest error %.1e, wrong signs %d\n",
              worst, wrong_sign);
  EXPECT_LT(worst, 1e-12);
  EXPECT_EQ(wrong_sign, 0);
}

TEST(MeshShape, SignedDistanceOfTheLPrism) {
  const TriangleMesh m = read("l_prism.dae");
  const MeshDistance distance(m);
  EXPECT_NEAR(distance({0.5, 0.5, 0.5}), -0.5, 1e-12);
  EXPECT_NEAR(distance({1.2, 1.2, 0.5}), 0.2, 1e-12);                 // outside the concave edge
  EXPECT_NEAR(distance({0.9, 0.9, 0.5}), -std::sqrt(0.02), 1e-12);    // inside, nearest the edge
  EXPECT_NEAR(distance({1.0 + 1e-9, 1.0 + 1e-9, 0.5}), 1e-9, 1e-15);  // next to the edge
  EXPECT_NEAR(distance({1.0 - 1e-9, 1.0 - 1e-9, 0.5}), -std::sqrt(2e-18), 1e-15);
  // The sign against the winding number, everywhere and near the concave edge; outside, the
  // distance against the union of the two boxes the L is made of.
  const scene::Shape arm_x = scene::Box{{2, 1, 1}}, arm_y = scene::Box{{1, 2, 1}};
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-0.5, 2.5), tiny(-1e-7, 1e-7);
  int wrong_sign = 0;
  double worst = 0.0;
  for (int k = 0; k < 20000; ++k) {
    Vec3 p(u(rng), u(rng), 0.5 * u(rng));
    if (k % 2 == 1) p.head<2>() = Eigen::Vector2d(1.0 + tiny(rng), 1.0 + tiny(rng));
    const double d = distance(p);
    wrong_sign += (d < 0) != (winding_number(m, p) > 0.5);
    if (d > 0)
      worst = std::max(
          worst, std::abs(d - std::min(boundary::signed_distance(arm_x, p - Vec3(1, 0.5, 0.5)),
                                       boundary::signed_distance(arm_y, p - Vec3(0.5, 1, 0.5)))));
  }
  std::printf(
      "  20000 points (half within 1e-7 of the concave edge): wrong signs %d, largest "
      "error outside %.1e\n",
      wrong_sign, worst);
  EXPECT_EQ(wrong_sign, 0);
  EXPECT_LT(worst, 1e-12);
}

TEST(MeshShape, MaxDistanceAnswersFarPointsFromTheBox) {
  const MeshDistance distance(read("l_prism.dae"));
  const Vec3 p(2.5, 2.5, 0.5);  // nearest the box corner edge at (2, 2); the L is farther
  const double exact = distance(p), quick = distance(p, 0.5);
  std::printf("  (2.5, 2.5, 0.5): exact %.6f, with max_distance 0.5 %.6f\n", exact, quick);
  EXPECT_NEAR(exact, std::sqrt(1.5 * 1.5 + 0.5 * 0.5), 1e-12);
  EXPECT_NEAR(quick, std::sqrt(0.5), 1e-12);
  EXPECT_NEAR(distance({0.5, 0.5, 0.5}, 0.1), -0.5, 1e-12);  // inside the box: always exact
}

TEST(MeshShape, LargeMeshMatchesTheBoxQuickly) {
  const TriangleMesh m = subdivided_cube(40);
  const auto start = std::chrono::steady_clock::now();
  const MeshDistance distance(m);
  const auto built = std::chrono::steady_clock::now();
  const scene::Shape box = scene::Box{Vec3::Ones()};
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-0.8, 0.8);
  double worst = 0.0;
  const int n = 100000;
  for (int k = 0; k < n; ++k) {
    const Vec3 p(u(rng), u(rng), u(rng));
    worst = std::max(worst, std::abs(distance(p) - boundary::signed_distance(box, p)));
  }
  const auto done = std::chrono::steady_clock::now();
  const auto ms = [](auto d) { return std::chrono::duration<double, std::milli>(d).count(); };
  std::printf("  %zu triangles: built in %.1f ms, %d queries in %.1f ms, largest error %.1e\n",
              m.triangles.size(), ms(built - start), n, ms(done - built), worst);
  EXPECT_LT(worst, 1e-12);
}

}  // namespace
}  // namespace hydrolink

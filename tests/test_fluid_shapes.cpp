// Fluids filled from SDF geometries (<shape> inside <fluid>, scene/fluid_shape.hpp): a box shape
// fills as the block of the same box; every shape holds its own volume on the lattice, turned,
// mirrored or not; and a <velocity> sets a fluid moving, which, in zero gravity and away from any
// wall, it keeps.
#include "body_worlds.hpp"
#include "validation_support.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

namespace hydrolink {
namespace {

constexpr double kRadius = 0.005, kD = 2.0 * kRadius;
constexpr double kPi = std::numbers::pi;

std::string fluid_world(const std::string &fill, const char *gravity = "0 0 -9.81") {
  return fmt::format(
      "<?xml version=\"1.0\"?>\n<sdf version=\"1.9\"><world name=\"shapes\">\n"
      "<gravity>{}</gravity>\n"
      "<plugin filename=\"hydrolink\" name=\"hydrolink::Fluid\">\n"
      "<particle_radius>{}</particle_radius>\n"
      "<fluid name=\"water\">{}</fluid>\n</plugin></world></sdf>\n",
      gravity, kRadius, fill);
}

std::unique_ptr<driver::World> build(const std::string &fill, const std::string &name,
                                     const char *gravity = "0 0 -9.81") {
  return driver::build_world(testing::load_text_world(fluid_world(fill, gravity), name));
}

std::vector<std::array<float, 3>> sorted_positions(const driver::World &w) {
  std::vector<std::array<float, 3>> out;
  for (const Vec3f &x : w.fluid.particles().x) out.push_back({x.x(), x.y(), x.z()});
  std::sort(out.begin(), out.end());
  return out;
}

std::string shape(const std::string &pose, const std::string &geometry) {
  return fmt::format("<shape><pose>{}</pose><geometry>{}</geometry></shape>", pose, geometry);
}

TEST(FluidShapes, ABoxShapeFillsAsTheBlockOfTheSameBox) {
  const auto block = build("<block><min>0 0 0</min><max>0.2 0.1 0.06</max></block>", "block");
  const auto box =
      build(shape("0.1 0.05 0.03 0 0 0", "<box><size>0.2 0.1 0.06</size></box>"), "box_shape");
  std::printf("  block: %zu particles, box shape: %zu\n", block->fluid.particles().size(),
              box->fluid.particles().size());
  EXPECT_EQ(block->fluid.particles().size(), 20u * 10u * 6u);
  EXPECT_EQ(sorted_positions(*box), sorted_positions(*block));
}

TEST(FluidShapes, EachShapeHoldsItsVolume) {
  const std::string cube = std::string(HYDROLINK_SOURCE_DIR) + "/tests/meshes/cube.obj";
  struct Case {
    const char *name;
    std::string fill;
    double volume;  // m^3
  };
  const double R = 0.1;
  const std::vector<Case> cases{
      {"sphere", shape("0 0 0 0 0 0", fmt::format("<sphere><radius>{}</radius></sphere>", R)),
       4.0 / 3.0 * kPi * R * R * R},
      {"cylinder turned 90 deg about x",
       shape("0 0 0 1.5707963 0 0",
             "<cylinder><radius>0.06</radius><length>0.2</length></cylinder>"),
       kPi * 0.06 * 0.06 * 0.2},
      {"capsule",
       shape("0.3 0 0 0 0.4 0", "<capsule><radius>0.05</radius><length>0.1</length></capsule>"),
       kPi * 0.05 * 0.05 * 0.1 + 4.0 / 3.0 * kPi * 0.05 * 0.05 * 0.05},
      {"ellipsoid",
       shape("0 0 0 0.2 0.3 0.5", "<ellipsoid><radii>0.12 0.08 0.05</radii></ellipsoid>"),
       4.0 / 3.0 * kPi * 0.12 * 0.08 * 0.05},
      {"box turned 30 deg about z",
       shape("0 0 0 0 0 0.5235988", "<box><size>0.2 0.1 0.08</size></box>"), 0.2 * 0.1 * 0.08},
      {"mirrored mesh cube",
       shape("0 0 0 0 0 0.3",
             fmt::format("<mesh><uri>{}</uri><scale>-0.15 0.1 0.12</scale></mesh>", cube)),
       0.15 * 0.1 * 0.12},
  };
  for (const Case &c : cases) {
    const auto world = build(c.fill, "volume");
    const double filled = static_cast<double>(world->fluid.particles().size()) * kD * kD * kD;
    std::printf("  %s: %zu particles, %.4e m^3 on the lattice, %.4e m^3 of shape (%+.2f %%)\n",
                c.name, world->fluid.particles().size(), filled, c.volume,
                100.0 * (filled / c.volume - 1.0));
    // The particles' lattice cells cover the shape up to its surface, within what the cells
    // cut by the surface give or take: about a per cent here.
    EXPECT_NEAR(filled, c.volume, 0.025 * c.volume) << c.name;
  }
}

TEST(FluidShapes, AMovingSphereKeepsItsVelocityInZeroGravity) {
  const Vec3 v(0.5, -0.2, 0.3);
  const auto world =
      build(fmt::format("<shape><pose>0 0 0 0 0 0</pose><geometry><sphere><radius>0.05</radius>"
                        "</sphere></geometry><velocity>{} {} {}</velocity></shape>",
                        v.x(), v.y(), v.z()),
            "moving_sphere", "0 0 0");
  auto centre = [&] {
    Vec3 sum = Vec3::Zero();
    for (const Vec3f &x : world->fluid.particles().x) sum += x.cast<double>();
    return Vec3(sum / static_cast<double>(world->fluid.particles().size()));
  };
  const Vec3 start = centre();
  constexpr double kTime = 0.2;
  testing::run_in_memory(*world, kTime, {});
  const Vec3 moved = centre() - start;
  std::printf("  %zu particles; centre moved %.5f %.5f %.5f m in %.1f s (v t = %.5f %.5f %.5f)\n",
              world->fluid.particles().size(), moved.x(), moved.y(), moved.z(), kTime,
              v.x() * kTime, v.y() * kTime, v.z() * kTime);
  EXPECT_LT((moved - v * kTime).norm(), 1e-3 * v.norm() * kTime);  // momentum is conserved
}

}  // namespace
}  // namespace hydrolink

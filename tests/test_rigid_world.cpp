// The rigid engine is built from the compiled world alone (scene::WorldConfig), never from the
// SDF file: it builds after the file is gone, and what only the rigid engine reads comes
// through, checked by physics. A block on a 20 degree slope slides with Coulomb's acceleration
// g (sin a - mu cos a) when its <mu> is below tan a, holds when above, and falls through the
// slope when their <collide_bitmask>s share no bit; its <mu> acts along <fdir1> and <mu2> across
// it. Mesh collisions, whose surfaces the engine sets apart from the others, slide and fall
// through as boxes do, also when a negative scale mirrors them (on a link and as the static
// slope).
#include "body_worlds.hpp"

#include "hydrolink/rigid/factory.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <numbers>

namespace hydrolink {
namespace {

constexpr double kSlope = 20.0 * std::numbers::pi / 180.0;
constexpr double kGravity = 9.81;
constexpr double kSide = 0.1;  // of the cubic block, m
constexpr const char *kSlopeBox = "<box><size>4 1 0.1</size></box>";

// The slope is a static box turned by kSlope about y, its top face through the origin; the
// block rests on it, turned with it. `surface` goes into the block's collision; the geometries
// are boxes unless given.
std::string slope_world(const std::string &surface, unsigned slope_bitmask = 0xffff,
                        std::string slope_geometry = kSlopeBox, std::string block_geometry = "") {
  if (block_geometry.empty())
    block_geometry = fmt::format("<box><size>{0} {0} {0}</size></box>", kSide);
  const Eigen::Matrix3d turn = Eigen::AngleAxisd(kSlope, Vec3::UnitY()).toRotationMatrix();
  const Vec3 slope_centre = turn * Vec3(0, 0, -0.05), block = turn * Vec3(0, 0, kSide / 2);
  const double m = 1.0, i = m * kSide * kSide / 6.0;
  return fmt::format(
      "<?xml version=\"1.0\"?>\n<sdf version=\"1.9\">\n  <world name=\"slope\">\n"
      "    <gravity>0 0 {0}</gravity>\n"
      "    <model name=\"slope\"><static>true</static><pose>{1} {2} {3} 0 {4} 0</pose>\n"
      "      <link name=\"l\"><collision name=\"top\"><geometry>{11}"
      "</geometry><surface><contact><collide_bitmask>{5}</collide_bitmask></contact></surface>"
      "</collision></link>\n    </model>\n"
      "    <model name=\"block\"><pose>{6} {7} {8} 0 {4} 0</pose>\n"
      "      <link name=\"link\"><inertial><mass>{9}</mass><inertia><ixx>{10}</ixx><iyy>{10}</iyy>"
      "<izz>{10}</izz></inertia></inertial>\n"
      "        <collision name=\"shape\"><geometry>{12}</geometry>{13}</collision>\n"
      "      </link>\n    </model>\n"
      "    <plugin filename=\"hydrolink\" name=\"hydrolink::Fluid\">\n"
      "      <particle_radius>0.01</particle_radius>\n"
      "      <fluid name=\"water\"><block><min>5 5 0</min><max>5.04 5.04 "
      "0.04</max></block></fluid>\n"
      "    </plugin>\n  </world>\n</sdf>\n",
      -kGravity, slope_centre.x(), slope_centre.y(), slope_centre.z(), kSlope, slope_bitmask,
      block.x(), block.y(), block.z(), m, i, slope_geometry, block_geometry, surface);
}

std::string friction(double mu) {
  return fmt::format(
      "<surface><friction><ode><mu>{0}</mu><mu2>{0}</mu2></ode></friction>"
      "</surface>",
      mu);
}

// Loads `text`, removes its file, builds the engine and lets the block go for `seconds`: returns
// how far its centre of mass moved.
Vec3 displacement(const std::string &text, const std::string &name, double seconds) {
  const scene::WorldConfig config = testing::load_text_world(text, name);
  std::filesystem::remove(config.file);
  auto world = rigid::make_rigid_world(config);
  std::vector<rigid::LinkState> links;
  world->read_links(links);
  const Vec3 start = links[0].center_of_mass;
  const std::vector<rigid::Wrench> none(1);
  while (world->time() < seconds - 1e-9) world->step(world->max_step(), none, {});
  world->read_links(links);
  return links[0].center_of_mass - start;
}

TEST(RigidWorld, SlidesWithCoulombsAccelerationBelowTheFrictionAngle) {
  constexpr double kMu = 0.2, kTime = 0.5;
  const Vec3 d = displacement(slope_world(friction(kMu)), "slope_slide", kTime);
  const double expected = kGravity * (std::sin(kSlope) - kMu * std::cos(kSlope));
  const double measured = 2.0 * d.norm() / (kTime * kTime);
  std::printf("  mu %.2f: %.4f m down the slope in %.1f s, a = %.4f m/s^2 (Coulomb %.4f)\n", kMu,
              d.norm(), kTime, measured, expected);
  EXPECT_LT(d.z(), 0.0);
  EXPECT_NEAR(measured, expected, 0.03 * expected);
}

// tests/meshes/cube.obj, the unit cube, scaled by `scale`.
std::string cube_mesh(const Vec3 &scale) {
  return fmt::format(
      "<mesh><uri>file://{}/tests/meshes/cube.obj</uri><scale>{} {} {}</scale></mesh>",
      HYDROLINK_SOURCE_DIR, scale.x(), scale.y(), scale.z());
}

TEST(RigidWorld, MirroredMeshesSlideAsTheBoxesTheyDescribe) {
  constexpr double kMu = 0.2, kTime = 0.5;
  const Vec3 box = displacement(slope_world(friction(kMu)), "slope_box", kTime);
  const Vec3 mirrored =
      displacement(slope_world(friction(kMu), 0xffff, cube_mesh(Vec3(-4, 1, -0.1)),
                               cube_mesh(Vec3(-kSide, kSide, kSide))),
                   "slope_mirrored", kTime);
  std::printf("  %.4f m down the slope as boxes, %.4f m as mirrored meshes\n", box.norm(),
              mirrored.norm());
  EXPECT_NEAR(mirrored.norm(), box.norm(), 0.02 * box.norm());
  EXPECT_NEAR(mirrored.z(), box.z(), 0.02 * std::abs(box.z()));
}

TEST(RigidWorld, HoldsAboveTheFrictionAngle) {
  constexpr double kMu = 0.5;  // tan 20 degrees = 0.364
  const Vec3 d = displacement(slope_world(friction(kMu)), "slope_hold", 0.5);
  std::printf("  mu %.2f: moved %.2e m in 0.5 s\n", kMu, d.norm());
  EXPECT_LT(d.norm(), 1e-3);
}

// Anisotropic friction, as the amphibot's passive wheels give its modules: <mu> acts along
// <fdir1> (in the collision's frame), <mu2> across it. With mu = 0.1 along the block's x, which
// points down the slope, and mu2 = 1 across, it slides with Coulomb's acceleration for 0.1; with
// fdir1 turned to y the high friction is down the slope and it holds. gz-physics' dartsim
// plugin passes <mu>, <mu2>, <fdir1>, <slip1>, <slip2> and the restitution to DART.
TEST(RigidWorld, FrictionIsLowAlongFdir1AndHighAcrossIt) {
  constexpr double kTime = 0.5;
  const auto surface = [](const char *fdir1) {
    return fmt::format(
        "<surface><friction><ode><mu>0.1</mu><mu2>1.0</mu2><fdir1>{}</fdir1></ode></friction>"
        "</surface>",
        fdir1);
  };
  const Vec3 along = displacement(slope_world(surface("1 0 0")), "slope_along", kTime);
  const Vec3 across = displacement(slope_world(surface("0 1 0")), "slope_across", kTime);
  const double expected = kGravity * (std::sin(kSlope) - 0.1 * std::cos(kSlope));
  const double measured = 2.0 * along.norm() / (kTime * kTime);
  std::printf("  fdir1 down the slope: a = %.4f m/s^2 (Coulomb with mu 0.1: %.4f); fdir1 across "
              "it: moved %.2e m in %.1f s\n",
              measured, expected, across.norm(), kTime);
  EXPECT_NEAR(measured, expected, 0.03 * expected);
  EXPECT_LT(across.norm(), 1e-3);
}

TEST(RigidWorld, FallsThroughASlopeWhoseBitmaskSharesNoBit) {
  constexpr double kTime = 0.2;
  const double free_fall = 0.5 * kGravity * kTime * kTime;
  for (const std::string &block : {std::string(), cube_mesh(Vec3::Constant(kSide))}) {
    const Vec3 d = displacement(
        slope_world("<surface><contact><collide_bitmask>1</collide_bitmask></contact></surface>", 2,
                    kSlopeBox, block),
        "slope_bitmask", kTime);
    std::printf("  %s block fell %.4f m in %.1f s (free fall %.4f m)\n",
                block.empty() ? "box" : "mesh", -d.z(), kTime, free_fall);
    EXPECT_NEAR(-d.z(), free_fall, 0.01 * free_fall);
  }
}

}  // namespace
}  // namespace hydrolink

// Building a world from its config: the fluid lattice starts at rest density, lattice points
// inside static collisions are removed, a thin floor holds the fluid as a thick one does, and
// infinite planes are sampled where the fluid goes.
#include "validation_support.hpp"

#include <gtest/gtest.h>

#include <cstdio>

namespace hydrolink {
namespace {

scene::WorldConfig open_block(const char *kernel) {
  scene::WorldConfig c;
  c.file = "test";
  c.parameters.set("particle_radius", 0.01);
  c.parameters.set("kernel", kernel);
  scene::FluidPhase water;
  water.name = "water";
  water.blocks.push_back({{0, 0, 0}, {0.2, 0.2, 0.2}});
  c.fluids.push_back(water);
  return c;
}

TEST(Build, LatticeStartsAtRestDensity) {
  for (const std::string_view kernel : sph::kernel_names()) {
    auto world = driver::build_world(open_block(std::string(kernel).c_str()));
    world->step(1e-9);  // computes densities, moves nothing
    const auto &p = world->fluid.particles();
    ASSERT_EQ(p.size(), 1000u);
    double worst = 0.0;
    for (std::size_t i = 0; i < p.size(); ++i) {
      const auto &x = p.x[i];
      if ((x.array() < 0.05f).any() || (x.array() > 0.15f).any()) continue;  // interior
      worst = std::max(worst, std::abs(p.density[i] / 1000.0 - 1.0));
    }
    std::printf("  %s: largest interior density deviation %.2e\n",
                std::string(kernel).c_str(), worst);
    EXPECT_LT(worst, 1e-5);
  }
}

// The density of the fluid's bottom layer (its middle) over a floor `thickness` thick.
double bottom_layer_density(const char *kernel, double thickness, std::size_t *floor_particles) {
  scene::WorldConfig c = open_block(kernel);
  scene::Collision floor;
  floor.name = "floor";
  floor.pose.translation() = Eigen::Vector3d(0.1, 0.1, -0.5 * thickness);
  floor.shape = scene::Box{{0.3, 0.3, thickness}};
  c.static_collisions.push_back(floor);
  auto world = driver::build_world(c);
  world->step(1e-9);  // computes densities, moves nothing
  *floor_particles = world->boundary.walls().count_of(0);
  const auto &p = world->fluid.particles();
  double sum = 0.0;
  int n = 0;
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p.x[i].z() < 0.02f && (p.x[i].head<2>().array() - 0.1f).abs().maxCoeff() < 0.05f)
      sum += p.density[i], ++n;
  return sum / n;
}

// A floor thinner than about three wall offsets is one sheet of boundary particles at its
// mid-plane (boundary/sampling.hpp), with volumes scaled for the sheet's depth: the fluid on it
// reads what it reads on a thick floor. Without the sheet, the two layers of a floor half a
// support thick lie within the fluid's support and it reads heavy (+6.6 % at r = 5 mm), and a
// tank of such walls blew up in its first step.
TEST(Build, AThinFloorHoldsTheFluidAsAThickOneDoes) {
  for (const std::string_view kernel : sph::kernel_names()) {
    const std::string k(kernel);
    std::size_t thick_count = 0, count = 0;
    const double thick = bottom_layer_density(k.c_str(), 0.08, &thick_count);
    for (const double supports : {0.5, 0.75}) {
      const double rho = bottom_layer_density(k.c_str(), supports * 0.04, &count);
      std::printf("  %s: bottom layer %.2f kg/m^3 on a floor %.2f supports thick (%zu boundary "
                  "particles), %.2f on one of 2 (%zu)\n",
                  k.c_str(), rho, supports, count, thick, thick_count);
      EXPECT_NEAR(rho, thick, 0.005 * thick) << k << ", " << supports << " supports";
      EXPECT_LT(count, thick_count / 2 + 1);  // one sheet, not two layers
    }
  }
}

TEST(Build, RemovesLatticePointsInsideStaticCollisions) {
  scene::WorldConfig c = open_block("cubic");
  scene::Collision box;
  box.name = "obstacle";
  box.pose.translation() = Eigen::Vector3d(0.1, 0.1, 0.1);
  box.shape = scene::Box{{0.1, 0.1, 0.1}};
  c.static_collisions.push_back(box);
  auto world = driver::build_world(c);
  // Lattice centres sit at 0.01 + 0.02 k; those at 0.05 .. 0.15 are inside the box or on its
  // faces (closer than half a radius): 6 per axis.
  EXPECT_EQ(world->removed_by_walls, 216u);
  for (const auto &x : world->fluid.particles().x)
    EXPECT_FALSE(((x.array() - 0.1f).abs() < 0.05f).all()) << x.transpose();
}

TEST(Build, PlaneIsSampledWhereTheFluidSpreads) {
  scene::WorldConfig c = open_block("cubic");
  c.parameters.set("particle_radius", 0.02);
  scene::Collision ground;
  ground.name = "ground";
  ground.shape = scene::Plane{{0, 0, 1}};
  c.static_collisions.push_back(ground);
  auto world = driver::build_world(c);
  const std::size_t initial = world->boundary.size();
  float lowest = 1e9f, farthest = 0.0f;
  testing::run_in_memory(*world, 0.6, [&](const driver::World &w, const sph::StepStats &) {
    for (const auto &x : w.fluid.particles().x) {
      lowest = std::min(lowest, x.z());
      farthest = std::max(farthest, x.head<2>().norm());
    }
  });
  std::printf("  boundary particles %zu -> %zu, fluid reached %.2f m out, lowest centre %.4f m\n",
              initial, world->boundary.size(), farthest, lowest);
  EXPECT_GT(world->boundary.size(), initial);  // tiles were added as the block spread
  EXPECT_GT(farthest, 0.5f);
  EXPECT_GT(lowest, -0.02f);  // nothing fell through: no centre a radius below the plane
}

}  // namespace
}  // namespace hydrolink

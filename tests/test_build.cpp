// Building a world from its config: the fluid lattice starts at rest density, lattice points
// inside static collisions are removed, and infinite planes are sampled where the fluid goes.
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

// Buoyancy (Archimedes' principle) through the two-way coupling: bodies lighter than water
// float at the draft rho_body / rho_water of their height, a heavier one sinks to the floor, and
// a sphere held under water feels rho g V upwards.
#include "body_worlds.hpp"

#include <gtest/gtest.h>

#include <cstdio>

namespace hydrolink {
namespace {

using testing::TankSpec;

constexpr double kRho = 1000.0, kG = 9.81;
const TankSpec kTank;  // 0.2 x 0.2 m, 0.08 m of water, particle radius 5 mm

// Mean over [from, until] of f(world, link state), sampled after every exchange.
template <class F>
double mean_after(driver::World &world, double from, double until, F &&f) {
  double sum = 0.0;
  long n = 0;
  testing::run_in_memory(world, until, [&](const driver::World &w, const sph::StepStats &) {
    if (w.fluid.time() < from) return;
    sum += f(w, testing::link_state(w, 0));
    ++n;
  });
  return sum / static_cast<double>(n);
}

// Free-surface height of the tank when a body with waterplane area `area` and vertical sides
// has its bottom at z_bottom: side^2 L = V_fluid + area (L - z_bottom).
double level_with_box(const driver::World &w, double area, double z_bottom) {
  const double a = kTank.side * kTank.side;
  return (testing::fluid_volume(w) - area * z_bottom) / (a - area);
}

struct Draft {
  double measured, expected;
};

// A 0.1 x 0.1 x 0.05 m box (stable upright for both densities: its beam is twice its height)
// released with its bottom on the water surface.
Draft floating_box_draft(double density, const char *solver = "dfsph") {
  const Eigen::Vector3d size(0.1, 0.1, 0.05);
  const std::string pose = fmt::format("0.1 0.1 {} 0 0 0", kTank.depth + size.z() / 2);
  scene::WorldConfig config = testing::load_text_world(
      testing::tank_world(kTank, testing::box_model("box", pose, size, density)),
      fmt::format("floating_box_{}_{}", density, solver));
  config.parameters.set("solver", solver);
  auto world = driver::build_world(config);
  const double area = size.x() * size.y();
  const double draft = mean_after(*world, 1.0, 3.0, [&](const driver::World &w, const auto &s) {
    const double bottom = s.center_of_mass.z() - size.z() / 2;
    return level_with_box(w, area, bottom) - bottom;
  });
  return {draft, density / kRho * size.z()};
}

TEST(Buoyancy, BoxesFloatAtTheirDraft) {
  for (const double density : {500.0, 800.0}) {
    const Draft d = floating_box_draft(density);
    std::printf("  box of %.0f kg/m^3: draft %.2f mm, expected %.2f mm (%+.1f %%)\n", density,
                1e3 * d.measured, 1e3 * d.expected, 100.0 * (d.measured / d.expected - 1.0));
    EXPECT_NEAR(d.measured, d.expected, 0.1 * d.expected) << density;
  }
}

TEST(Buoyancy, BoxFloatsAtItsDraftWithIisph) {
  const Draft d = floating_box_draft(500.0, "iisph");
  std::printf("  iisph, box of 500 kg/m^3: draft %.2f mm, expected %.2f mm (%+.1f %%)\n",
              1e3 * d.measured, 1e3 * d.expected, 100.0 * (d.measured / d.expected - 1.0));
  EXPECT_NEAR(d.measured, d.expected, 0.1 * d.expected);
}

TEST(Buoyancy, SphereFloatsHalfImmersed) {
  const double radius = 0.03, diameter = 2 * radius;
  auto world = driver::build_world(testing::load_text_world(
      testing::tank_world(
          kTank,
          testing::sphere_model("ball", fmt::format("0.1 0.1 {} 0 0 0", kTank.depth + 0.5 * radius),
                                radius, 500.0)),
      "floating_sphere"));
  // Free surface L with a cap of height c = L - (z - R) under water:
  // side^2 L = V_fluid + pi c^2 (3 R - c) / 3, solved by fixed-point iteration.
  const double a = kTank.side * kTank.side;
  auto level = [&](const driver::World &w, double z) {
    double l = testing::fluid_volume(w) / a;
    for (int k = 0; k < 50; ++k) {
      const double c = std::clamp(l - (z - radius), 0.0, diameter);
      l = (testing::fluid_volume(w) + std::numbers::pi * c * c * (3 * radius - c) / 3) / a;
    }
    return l;
  };
  const double emergence = mean_after(*world, 1.0, 3.0, [&](const driver::World &w, const auto &s) {
    return s.center_of_mass.z() - level(w, s.center_of_mass.z());
  });
  std::printf("  sphere of 500 kg/m^3: centre %.2f mm above the surface (%.1f %% of D)\n",
              1e3 * emergence, 100 * emergence / diameter);
  EXPECT_LT(std::abs(emergence), 0.1 * diameter);
}

TEST(Buoyancy, HeavyBoxSinksToTheFloor) {
  const Eigen::Vector3d size(0.1, 0.1, 0.05);
  auto world = driver::build_world(testing::load_text_world(
      testing::tank_world(
          kTank,
          testing::box_model("box", fmt::format("0.1 0.1 {} 0 0 0", kTank.depth + size.z() / 2),
                             size, 1500.0)),
      "sinking_box"));
  const double bottom = mean_after(*world, 1.5, 2.0, [&](const driver::World &, const auto &s) {
    return s.center_of_mass.z() - size.z() / 2;
  });
  std::printf("  box of 1500 kg/m^3: bottom %.2f mm above the floor after 1.5-2 s\n", 1e3 * bottom);
  // At most one particle layer stays trapped under the flat bottom: the resolution limit.
  EXPECT_LT(std::abs(bottom), 2.0 * kTank.radius);
}

// The sphere is 16 particle radii across: at 12 the single boundary layer's curvature makes the
// fluid come closer than on a flat wall and the lift reads 6-9 % low.
TEST(Buoyancy, HeldSphereFeelsTheWeightOfTheWaterItDisplaces) {
  const double radius = 0.04;
  TankSpec tank = kTank;
  tank.depth = 0.14;
  const std::string hold =
      "      <joint name=\"hold\" type=\"fixed\"><parent>world</parent><child>link</child>"
      "</joint>\n";
  auto world = driver::build_world(testing::load_text_world(
      testing::tank_world(
          tank, testing::sphere_model("ball", "0.1 0.1 0.06 0 0 0", radius, 2000.0, hold)),
      "held_sphere"));
  const double expected = kRho * kG * 4.0 / 3.0 * std::numbers::pi * radius * radius * radius;
  const double lift = mean_after(*world, 0.5, 2.0, [](const driver::World &w, const auto &) {
    return w.exchange.wrenches.at(0).force.z();
  });
  std::printf("  held sphere: fluid force %.4f N upwards, rho g V = %.4f N (%+.2f %%)\n", lift,
              expected, 100.0 * (lift / expected - 1.0));
  EXPECT_NEAR(lift, expected, 0.05 * expected);
}

}  // namespace
}  // namespace hydrolink

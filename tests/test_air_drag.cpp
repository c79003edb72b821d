// The air drag (sph/forces/air_drag.hpp) against experiment: water drops falling in still air
// reach the terminal speeds Gunn & Kinzer (1949, J. Meteorol. 6) measured, a drop in a wind
// drifts with the wind, and a cube of fluid facing a wind feels a cube's drag.
#include "body_worlds.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

namespace hydrolink {
namespace {

constexpr double kPi = std::numbers::pi;

// One block of water of n^3 particles of radius r at the origin, in `air`, under `gravity`. A
// lone drop has no neighbours for the Courant bound to protect: cfl 1 only shortens the run.
std::string drop_world(double r, int n, const std::string &gravity, const std::string &air,
                       const std::string &material = "") {
  return fmt::format(
      "<?xml version=\"1.0\"?>\n<sdf version=\"1.9\">\n  <world name=\"drops\">\n"
      "    <gravity>{0}</gravity>\n"
      "    <plugin filename=\"hydrolink\" name=\"hydrolink::Fluid\">\n"
      "      <particle_radius>{1}</particle_radius><cfl>{5}</cfl>\n      {3}\n"
      "      <fluid name=\"water\">{4}<block><min>0 0 0</min><max>{2} {2} "
      "{2}</max></block></fluid>\n"
      "    </plugin>\n  </world>\n</sdf>\n",
      gravity, r, 2.0 * r * n, air, material, n == 1 ? 1.0 : 0.4);
}

// The diameter of the drop an isolated particle stands for: the sphere of its mass.
double drop_diameter(const driver::World &world) {
  const auto &p = world.fluid.particles();
  return std::cbrt(6.0 * p.mass[0] / (kPi * p.rest_density[0]));
}

// A particle radius whose particle is a drop of diameter D (the lattice's mass scales with r^3).
double radius_for_drop(double D, const std::string &air) {
  const double r = 0.5 * D;
  auto world =
      driver::build_world(testing::load_text_world(drop_world(r, 1, "0 0 0", air), "drop"));
  return r * D / drop_diameter(*world);
}

struct Fall {
  double diameter, speed, speed_change;  // m, m/s; the last 0.2 s's relative speed change
  Eigen::Vector3d velocity;
  double beyond_wind;  // m/s: the most the velocity along the wind ever exceeded it
};

Fall fall(double D, double seconds, const std::string &air, const std::string &gravity,
          const std::string &material) {
  const double r = radius_for_drop(D, air);
  auto world = driver::build_world(
      testing::load_text_world(drop_world(r, 1, gravity, air, material), "drop"));
  // The wind's direction: the drop's velocity along it never passes the wind's speed.
  const Eigen::Vector3d wind = world->fluid.model().air.velocity.cast<double>();
  double beyond = 0.0;
  const auto watch = [&](const driver::World &w, const sph::StepStats &) {
    if (wind.norm() > 0.0)
      beyond = std::max(
          beyond, w.fluid.particles().v[0].cast<double>().dot(wind.normalized()) - wind.norm());
  };
  testing::run_in_memory(*world, seconds - 0.2, watch);
  const double speed_before = world->fluid.particles().v[0].norm();
  testing::run_in_memory(*world, seconds, watch);
  const Eigen::Vector3d v = world->fluid.particles().v[0].cast<double>();
  return {drop_diameter(*world), v.norm(), std::abs(v.norm() / speed_before - 1.0), v, beyond};
}

constexpr const char *kStillAir = "<air/>";
constexpr const char *kWater = "<surface_tension>0.0728</surface_tension>";

// Gunn & Kinzer's terminal speeds of water drops in still air at 20 C, 1013 hPa: 4.03 m/s at
// 1 mm, 6.49 m/s at 2 mm. Gissler et al.'s drag law with the TAB deformation is a model of a
// deforming drop, not a fit: the 15 % tolerance is the issue's. Both drops are terminal after
// 4 s (their relaxation time v_t / g is under 0.75 s).
TEST(AirDrag, DropsFallAtGunnAndKinzersTerminalSpeeds) {
  const struct { double diameter, measured; } drops[] = {{1e-3, 4.03}, {2e-3, 6.49}};
  for (const auto &d : drops) {
    for (const char *material : {kWater, ""}) {
      const Fall f = fall(d.diameter, 4.0, kStillAir, "0 0 -9.81", material);
      std::printf(
          "  %.3f mm drop%s: terminal speed %.3f m/s (Gunn & Kinzer %.2f, %+.1f %%), "
          "last 0.2 s changed it by %.1e\n",
          1e3 * f.diameter, *material ? ", sigma 0.0728" : ", round (no sigma)", f.speed,
          d.measured, 100.0 * (f.speed / d.measured - 1.0), f.speed_change);
      EXPECT_NEAR(f.diameter, d.diameter, 1e-9);
      EXPECT_LT(f.speed_change, 1e-3);
      EXPECT_NEAR(f.speed, d.measured, 0.15 * d.measured);
    }
  }
}

// A 1 mm drop released at rest in a 3 m/s horizontal wind: after 3 s it moves with the wind
// horizontally (the horizontal relative speed decays with the drag's time constant, under 0.7 s
// here) and falls at its terminal speed. In zero gravity the wind alone drives it, ever more
// weakly as the relative speed falls (the quadratic drag's approach is slow), and never past the
// wind's speed (the implicit update); the kinetic energy it gains is the air's work
// (StepStats::forces_work), which the divergence watch's energy check must count or the run
// stops.
TEST(AirDrag, DropDriftsWithTheWind) {
  const std::string wind = "<air><velocity>3 0 0</velocity></air>";
  const Fall still = fall(1e-3, 3.0, kStillAir, "0 0 -9.81", kWater);
  const Fall windy = fall(1e-3, 3.0, wind, "0 0 -9.81", kWater);
  const Fall weightless = fall(1e-3, 3.0, wind, "0 0 0", kWater);
  std::printf(
      "  in a 3 m/s wind: velocity (%.4f, %.4f, %.4f) m/s; still air: fall %.4f m/s; "
      "without gravity: (%.4f, %.4f, %.4f) m/s\n",
      windy.velocity.x(), windy.velocity.y(), windy.velocity.z(), still.velocity.z(),
      weightless.velocity.x(), weightless.velocity.y(), weightless.velocity.z());
  EXPECT_NEAR(windy.velocity.x(), 3.0, 0.01 * 3.0);
  EXPECT_NEAR(windy.velocity.y(), 0.0, 1e-6);
  EXPECT_NEAR(windy.velocity.z(), still.velocity.z(), 0.01 * std::abs(still.velocity.z()));
  EXPECT_GT(weightless.velocity.x(), 0.9 * 3.0);
  EXPECT_LE(weightless.beyond_wind, 0.0);
  EXPECT_LE(windy.beyond_wind, 0.0);
  EXPECT_NEAR(weightless.velocity.norm(), std::abs(weightless.velocity.x()), 1e-6);
}

// A cube of fluid, 12 particles on a side, at rest in zero gravity facing a 5 m/s wind along
// +x: its particles shield each other, so in the first step only the upwind face is dragged,
// and the total is a cube's drag, 1/2 rho_a C_D a^2 |u|^2 with C_D = 1.05 for a cube face-on
// (Hoerner 1965, "Fluid-Dynamic Drag", 3-16). The occlusion model is approximate; 15 %.
TEST(AirDrag, CubeOfFluidFeelsACubesDrag) {
  const int n = 12;
  const double r = 0.002, u = 5.0, rho_a = 1.2;
  auto world = driver::build_world(testing::load_text_world(
      drop_world(r, n, "0 0 0", "<air><velocity>5 0 0</velocity></air>"), "cube"));
  Eigen::Vector3d impulse = Eigen::Vector3d::Zero();
  double dt = 0.0;
  testing::run_in_memory(*world, 0.01, [&](const driver::World &, const sph::StepStats &s) {
    if (dt == 0.0) impulse = s.air_impulse, dt = s.dt;
  });
  const double side = 2.0 * r * n;
  const double cube = 0.5 * rho_a * 1.05 * side * side * u * u;
  const Eigen::Vector3d force = impulse / dt;
  std::printf(
      "  cube of %d^3 particles, side %.3f m, wind %.1f m/s: first-step drag (%.4e, %.1e, "
      "%.1e) N; a cube's %.4e N (%+.1f %%)\n",
      n, side, u, force.x(), force.y(), force.z(), cube, 100.0 * (force.x() / cube - 1.0));
  EXPECT_NEAR(force.x(), cube, 0.15 * cube);
  EXPECT_NEAR(force.y(), 0.0, 1e-3 * cube);
  EXPECT_NEAR(force.z(), 0.0, 1e-3 * cube);
}

}  // namespace
}  // namespace hydrolink

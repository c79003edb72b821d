// Every coupling of the elastic solids at once, with nothing outside to take momentum (no wall):
// a free cube link wears a rubber beam (its root carried, <attach><link>), a ball of water
// falls onto the beam's free part (solid and fluid), and a free rubber ball hits the link's far
// face obliquely, with friction (solid and moving link). In zero gravity the momentum of water,
// solids and link together stays what it was; under gravity, everything falling freely, it grows by
// the total weight times the time (Newton's third law in every exchange).
#include "body_worlds.hpp"
#include "validation_support.hpp"

#include <gtest/gtest.h>

#include <cstdio>

namespace hydrolink {
namespace {

constexpr double kLinkMass = 0.2, kLinkSide = 0.04;

std::string all_couplings_world(const std::string &gravity) {
  const double inertia = kLinkMass * kLinkSide * kLinkSide / 6.0;
  return fmt::format(
      R"(<?xml version="1.0"?>
<sdf version="1.9"><world name="all_couplings">
  <gravity>{0}</gravity>
  <model name="hub">
    <link name="link">
      <inertial><mass>{1}</mass><inertia><ixx>{2}</ixx><iyy>{2}</iyy><izz>{2}</izz></inertia>
      </inertial>
      <collision name="shape"><geometry><box><size>{3} {3} {3}</size></box></geometry></collision>
    </link>
  </model>
  <plugin filename="hydrolink" name="hydrolink::Fluid">
    <particle_radius>0.005</particle_radius>
    <fluid name="water"><shape><pose>0.1 0 0.07 0 0 0</pose>
      <geometry><sphere><radius>0.025</radius></sphere></geometry><velocity>0 0 -1</velocity>
    </shape></fluid>
    <solid name="beam"><young_modulus>1e6</young_modulus>
      <shape><geometry><box><size>0.04 0.03 0.03</size></box></geometry></shape>
      <shape><pose>0.08 0 0 0 0 0</pose><geometry><box><size>0.12 0.03 0.03</size></box>
      </geometry></shape>
      <attach><link>hub::link</link><geometry><box><size>0.04 0.04 0.04</size></box></geometry>
      </attach>
    </solid>
    <solid name="ball"><young_modulus>2e5</young_modulus><friction>1</friction>
      <shape><pose>-0.06 0 0 0 0 0</pose><geometry><sphere><radius>0.02</radius></sphere>
      </geometry><velocity>0.5 0 0.25</velocity></shape>
    </solid>
  </plugin></world></sdf>
)",
      gravity, kLinkMass, inertia, kLinkSide);
}

struct Parts {
  Eigen::Vector3d fluid = Eigen::Vector3d::Zero(), beam = Eigen::Vector3d::Zero(),
                  ball = Eigen::Vector3d::Zero(), link = Eigen::Vector3d::Zero();
  double mass = 0.0;  // kg, all of it
  Eigen::Vector3d total() const { return fluid + beam + ball + link; }
};

// The link's momentum with its carried particles (part of it for the rigid engine); the solids'
// free particles by solid.
Parts momentum(const driver::World &w) {
  Parts p;
  p.fluid = testing::fluid_momentum(w.fluid.particles());
  p.mass = testing::fluid_mass(w.fluid.particles());
  const sph::ElasticSolids &s = w.solids;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s.held()[i]) continue;
    (s.body_of()[i] == 0 ? p.beam : p.ball) += s.mass(i) * s.v()[i];
    p.mass += s.mass(i);
  }
  const scene::Link &loaded = w.carriage.loaded_links().at(0);
  p.link = loaded.mass * testing::link_state(w, 0).linear_velocity;
  p.mass += loaded.mass;
  return p;
}

TEST(SolidMomentum, WaterSolidsAndALinkTogetherKeepTheirMomentum) {
  auto world = driver::build_world(
      testing::load_text_world(all_couplings_world("0 0 0"), "all_couplings_zero_g"));
  const Parts start = momentum(*world);
  double drift = 0.0;
  testing::run_in_memory(*world, 0.2, [&](const driver::World &w, const sph::StepStats &) {
    drift = std::max(drift, (momentum(w).total() - start.total()).norm());
  });
  const Parts end = momentum(*world);
  std::printf(
      "  momentum %.4g kg m/s; changes over 0.2 s: water %+.4f %+.4f, beam %+.4f %+.4f, ball "
      "%+.4f %+.4f, link %+.4f %+.4f (x, z); total drift at most %.2g of it\n",
      start.total().norm(), end.fluid.x() - start.fluid.x(), end.fluid.z() - start.fluid.z(),
      end.beam.x() - start.beam.x(), end.beam.z() - start.beam.z(),
      end.ball.x() - start.ball.x(), end.ball.z() - start.ball.z(),
      end.link.x() - start.link.x(), end.link.z() - start.link.z(),
      drift / start.total().norm());
  // Each exchange happened: the water gave the beam a good part of its momentum, the ball the
  // link a good part of its own, and friction took a tenth of the ball's momentum along the face
  // (without it, it keeps that, the face frictionless).
  EXPECT_GT(end.fluid.z() - start.fluid.z(), 0.1 * std::abs(start.fluid.z()));
  EXPECT_LT(end.ball.x() - start.ball.x(), -0.1 * start.ball.x());
  EXPECT_GT(end.link.x() - start.link.x(), 0.05 * start.ball.x());
  EXPECT_LT(end.ball.z() - start.ball.z(), -0.1 * start.ball.z());
  // The solids' solve stops at a relative residual of 1e-6, the carried particles' reaction is
  // explicit: 1e-4 of the momentum, as for a carried beam alone (test_solid_attachment).
  EXPECT_LT(drift, 1e-4 * start.total().norm());
}

TEST(SolidMomentum, WaterSolidsAndALinkFallTogether) {
  auto world = driver::build_world(
      testing::load_text_world(all_couplings_world("0 0 -9.81"), "all_couplings_falling"));
  const Parts start = momentum(*world);
  const double t = 0.2;
  testing::run_in_memory(*world, t, [](const driver::World &, const sph::StepStats &) {});
  const Eigen::Vector3d gained = momentum(*world).total() - start.total();
  const Eigen::Vector3d weight = start.mass * Eigen::Vector3d(0, 0, -9.81);
  const double elapsed = world->fluid.time();
  std::printf(
      "  %.4g kg fall for %.4f s: momentum gained (%.4g, %.4g, %.6g) kg m/s against the "
      "weight's impulse %.6g (%.2g of it off)\n",
      start.mass, elapsed, gained.x(), gained.y(), gained.z(), weight.z() * elapsed,
      (gained - weight * elapsed).norm() / (weight.norm() * elapsed));
  EXPECT_LT((gained - weight * elapsed).norm(), 1e-4 * weight.norm() * elapsed);
}

}  // namespace
}  // namespace hydrolink

// The exchange between fluid and rigid bodies: Newton's third law holds to round-off, a body
// placed overlapping the fluid at t = 0 does not blow it up, and in the dam break with a
// floating box the box is carried downstream, bounces off the far wall and no fluid particle
// ever enters it.
#include "body_worlds.hpp"
#include "hydrolink/sph/forces/force.hpp"
#include "hydrolink/sph/solvers/registry.hpp"

#include "hydrolink/boundary/sampling.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <utility>

namespace hydrolink {
namespace {

using testing::TankSpec;

Eigen::Vector3d fluid_momentum(const driver::World &w) {
  return testing::fluid_momentum(w.fluid.particles());
}

double fluid_mass(const driver::World &w) { return testing::fluid_mass(w.fluid.particles()); }

// A box dropped into the tank from above the water: walls and body push the fluid hard. For
// every registered pressure solver, with every registered force on, in water and in two fluids
// of different density and viscosity (whose pair forces must cancel too; the oil has vorticity,
// surface tension and a boundary viscosity of its own, the water beside it none), and beside a
// paste whose viscosity the implicit solve integrates, all in a wind: each stage's boundary
// reaction must balance what it gave the fluid, and the air's push is StepStats::air_impulse.
TEST(Coupling, FluidMomentumChangeIsGravityPlusBoundaryImpulses) {
  const std::string wind = "<air><velocity>1 0.5 0</velocity></air>";
  TankSpec water;
  water.fluids = wind +
                 "<fluid name=\"water\"><vorticity>1e-4</vorticity>"
                 "<surface_tension>0.0728</surface_tension>"
                 "<block><min>0 0 0</min><max>0.2 0.2 0.08</max></block></fluid>";
  TankSpec two_fluids;
  two_fluids.fluids =
      wind +
      "<fluid name=\"oil\"><density>800</density><viscosity>1e-4</viscosity>"
      "<boundary_viscosity>1e-3</boundary_viscosity><vorticity>1e-4</vorticity>"
      "<surface_tension>0.03</surface_tension>"
      "<block><min>0 0 0</min><max>0.2 0.1 0.08</max></block></fluid>"
      "<fluid name=\"water\"><block><min>0 0.1 0</min><max>0.2 0.2 0.08</max></block></fluid>";
  TankSpec paste = two_fluids;
  paste.fluids.replace(paste.fluids.find("1e-4"), 4, "0.05");  // implicit (Viscosity::make)
  const std::pair<const char *, TankSpec> tanks[] = {
      {"water", water}, {"oil beside water", two_fluids}, {"paste (implicit) beside water", paste}};
  for (const auto &[label, tank] : tanks) {
    for (const sph::PressureSolverEntry &solver : sph::pressure_solvers()) {
      scene::WorldConfig config = testing::load_text_world(
          testing::tank_world(
              tank, testing::box_model("box", "0.1 0.1 0.12 0.3 0.2 0", {0.1, 0.1, 0.05}, 600.0)),
          "newton");
      config.parameters.set("solver", std::string(solver.name));
      auto world = driver::build_world(config);
      world->boundary.set_wall_reactions(true);
      // A force added to the registry must be turned on here too (water's defaults and the
      // wind turn on the ones there are).
      ASSERT_EQ(world->fluid.forces().size(), sph::forces().size());
      const double mass = fluid_mass(*world);
      Eigen::Vector3d before = fluid_momentum(*world);
      double worst = 0.0, typical = 0.0;
      long steps = 0;
      testing::run_in_memory(*world, 0.4, [&](const driver::World &w, const sph::StepStats &s) {
        const Eigen::Vector3d after = fluid_momentum(w);
        Eigen::Vector3d expected = mass * s.dt * w.config.gravity + s.air_impulse;
        double scale = expected.norm();
        for (const sph::BoundaryImpulse &j : w.fluid.boundary_impulses()) {
          expected -= j.linear;  // the owner's impulse, reversed
          scale += j.linear.norm();
        }
        worst = std::max(worst, (after - before - expected).norm() / scale);
        typical += scale;
        ++steps;
        before = after;
      });
      std::printf(
          "  %s, %s: %ld steps: largest |dP - M g dt - sum J| / (|M g dt| + sum |J|) = %.2e; mean "
          "impulse scale %.3e N s\n",
          label, std::string(solver.name).c_str(), steps, worst, typical / steps);
      // Every velocity change is a float sum of ~50 terms per particle over a few thousand
      // particles: round-off of order 1e-6 of the impulses exchanged, far below any physical
      // effect.
      EXPECT_LT(worst, 1e-4) << solver.name;
    }
  }
}

// The walls' impulse is summed only when asked for; the links' impulses are the same either way.
TEST(Coupling, WallReactionsAreSummedOnlyWhenAskedFor) {
  const std::string text = testing::tank_world(
      TankSpec{}, testing::box_model("box", "0.1 0.1 0.12 0.3 0.2 0", {0.1, 0.1, 0.05}, 600.0));
  auto quiet = driver::build_world(testing::load_text_world(text, "walls_quiet"));
  auto asked = driver::build_world(testing::load_text_world(text, "walls_asked"));
  asked->boundary.set_wall_reactions(true);
  for (int k = 0; k < 30; ++k) {
    quiet->step(1.0);
    asked->step(1.0);
    const auto &q = quiet->fluid.boundary_impulses(), &a = asked->fluid.boundary_impulses();
    ASSERT_EQ(q.size(), 2u);
    EXPECT_EQ(q[0].linear, Eigen::Vector3d::Zero()) << "step " << k;
    EXPECT_EQ(q[1].linear, a[1].linear) << "step " << k;
    EXPECT_EQ(q[1].angular, a[1].angular) << "step " << k;
  }
  // The water rests on the floor: the walls take its weight.
  const double weight = fluid_mass(*asked) * asked->config.gravity.norm();
  const double dt = asked->fluid.clock().dt;
  std::printf("  wall impulse per step over M g dt after 30 steps: %.3f\n",
              asked->fluid.boundary_impulses()[0].linear.z() / (-weight * dt));
  EXPECT_GT(-asked->fluid.boundary_impulses()[0].linear.z(), 0.5 * weight * dt);
}

TEST(Coupling, BodyOverlappingTheFluidAtStartDoesNotExplode) {
  const TankSpec tank;
  // Half of the box inside the water block, as if dropped in without care.
  auto world = driver::build_world(testing::load_text_world(
      testing::tank_world(tank,
                          testing::box_model("box", "0.1 0.1 0.07 0 0 0", {0.1, 0.1, 0.05}, 500.0)),
      "overlap"));
  std::printf("  %zu fluid particles removed where the box overlapped them\n",
              world->removed_by_links);
  EXPECT_GT(world->removed_by_links, 0u);
  float fastest = 0.0f;
  double body = 0.0;
  testing::run_in_memory(*world, 0.5, [&](const driver::World &w, const sph::StepStats &) {
    for (const auto &v : w.fluid.particles().v) fastest = std::max(fastest, v.norm());
    body = std::max(body, testing::link_state(w, 0).linear_velocity.norm());
  });
  // Nothing here falls farther than the tank is deep: free-fall speed over 0.2 m is 2 m/s.
  const double bound = std::sqrt(2.0 * 9.81 * tank.height);
  std::printf("  fastest fluid particle %.3f m/s, body %.3f m/s (bound %.2f m/s)\n", fastest, body,
              bound);
  EXPECT_LT(fastest, bound);
  EXPECT_LT(body, bound);
}

TEST(Coupling, DamBreakCarriesTheBoxIntoTheWallAndBack) {
  auto world = driver::build_world(testing::load_text_world(
      [] {
        std::ifstream in(std::string(HYDROLINK_SOURCE_DIR) + "/worlds/dam_break_box.sdf");
        return std::string(std::istreambuf_iterator<char>(in), {});
      }(),
      "dam_break_box"));
  const scene::Collision &hull = world->config.links.at(0).collisions.at(0);
  const boundary::ShapeDistance distance(hull.shape);
  double fastest_forward = 0.0, first_backward = -1.0, reached = 0.0, deepest = 0.0;
  testing::run_in_memory(*world, 1.5, [&](const driver::World &w, const sph::StepStats &) {
    const rigid::LinkState s = testing::link_state(w, 0);
    const double vx = s.linear_velocity.x(), t = w.fluid.time();
    fastest_forward = std::max(fastest_forward, vx);
    reached = std::max(reached, s.center_of_mass.x());
    if (first_backward < 0.0 && fastest_forward > 0.5 && vx < -0.1) first_backward = t;
    const Eigen::Isometry3d to_hull = (s.pose * hull.pose).inverse();
    for (const auto &x : w.fluid.particles().x)
      deepest = std::max(deepest, -distance(to_hull * x.cast<double>(), 0.0));
  });
  std::printf(
      "  box: fastest +x speed %.2f m/s, reached x = %.3f m (wall at 1.6 m), moving back "
      "from t = %.2f s; deepest fluid centre %.2f mm inside its surface, boundary layer at "
      "%.2f mm\n",
      fastest_forward, reached, first_backward, 1e3 * deepest,
      1e3 * world->boundary.walls().offset());
  EXPECT_GT(fastest_forward, 0.5);        // carried by the surge
  EXPECT_GT(reached, 1.6 - 0.08 - 0.05);  // its half-width from the wall, within a few particles
  EXPECT_GT(first_backward, 0.0);         // and pushed back after the hit
  // Inside means behind the box's boundary layer, which sits wall_offset below its surface: a
  // centre between the two is a particle pressed against the box (at rest, centres stay a
  // radius outside the surface).
  EXPECT_LT(deepest, world->boundary.walls().offset());
}

}  // namespace
}  // namespace hydrolink

// Emitters and sinks: the mass an emitter puts out, and the mass that crosses a plane downstream,
// against rho A v t, from a fixed nozzle and from one a joint carries sideways; a sink that
// takes the jet; the jet's push on a free nozzle; ids that stay unique while particles enter and
// leave; the escape floor, which takes the water that runs off a table once it has fallen below
// everything, and exists only where the world has a bottom.
#include "body_worlds.hpp"

#include "hydrolink/sph/emitter.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <map>
#include <set>

namespace hydrolink {
namespace {

constexpr double kRadius = 0.002, kDiameter = 0.02, kSpeed = 0.5, kRho = 1000.0;
constexpr double kPlane = 0.03;  // m above the nozzle: where the flux is counted
constexpr double kSink = 0.12;   // m above the nozzle: the sink's lower face

// A jet of water in zero gravity: a circular emitter at the origin pointing up, a sink across
// the jet above it, and `models` (a nozzle carrier). `link` puts the emitter on a link.
std::string jet_world(const std::string &link, const std::string &models) {
  return fmt::format(R"(<?xml version="1.0"?>
<sdf version="1.9">
  <world name="jet">
    <gravity>0 0 0</gravity>
    <plugin filename="hydrolink" name="hydrolink::Fluid">
      <particle_radius>{}</particle_radius>
      <fluid name="water">
        <emitter><size>{}</size><speed>{}</speed><start_time>0.02</start_time>{}</emitter>
        <sink><pose>0 0 {} 0 0 0</pose><size>1 1 0.05</size></sink>
      </fluid>
    </plugin>
{}  </world>
</sdf>
)",
                     kRadius, kDiameter, kSpeed, link, kSink + 0.025, models);
}

// A collisionless carriage that a prismatic joint drives along x at `speed` from the start.
std::string carriage(double speed) {
  return fmt::format(R"(    <model name="carriage">
      <link name="nozzle">
        <inertial><mass>1</mass><inertia><ixx>1e-3</ixx><iyy>1e-3</iyy><izz>1e-3</izz></inertia></inertial>
      </link>
      <joint name="rail" type="prismatic">
        <parent>world</parent><child>nozzle</child>
        <axis><xyz>1 0 0</xyz></axis>
      </joint>
      <plugin filename="hydrolink" name="hydrolink::JointVelocity">
        <ramp_time>0</ramp_time>
        <joint name="rail"><velocity>{}</velocity></joint>
      </plugin>
    </model>
)",
                     speed);
}

struct Flux {
  double emitted = 0.0, crossed = 0.0;  // kg/s over the window
  double mean_vx = 0.0;                 // of the particles past the plane at the window's end
};

// Mass emitted, and mass past the plane (still in the fluid or taken by the sink), between
// t0 and t1.
Flux measure(driver::World &world, double t0, double t1) {
  struct Count {
    double emitted = 0.0, past = 0.0;
  } at0, at1;
  double vx = 0.0;
  auto count = [&](const driver::World &w) {
    const auto &p = w.fluid.particles();
    const double m = p.mass.empty() ? 0.0 : p.mass[0];
    Count c{m * double(w.flow.state().emitted), m * double(w.flow.state().removed)};
    vx = 0.0;
    int n = 0;
    for (std::size_t i = 0; i < p.size(); ++i)
      if (p.x[i].z() > kPlane) {
        c.past += m;
        vx += p.v[i].x();
        ++n;
      }
    vx /= std::max(n, 1);
    return c;
  };
  bool first = true;
  testing::run_in_memory(world, t1, [&](const driver::World &w, const sph::StepStats &) {
    if (first && w.fluid.time() >= t0 - 1e-9) {
      at0 = count(w);
      first = false;
    }
  });
  at1 = count(world);
  const double dt = world.fluid.time() - t0;
  return {(at1.emitted - at0.emitted) / dt, (at1.past - at0.past) / dt, vx};
}

double expected_flux() { return kRho * std::numbers::pi / 4.0 * kDiameter * kDiameter * kSpeed; }

// The opening of a 5-diameter circle holds the 21 lattice points whose cells' centres lie in it,
// and its layers are spaced so that they carry rho0 A per unit length.
TEST(Emitter, OpeningIsTheLatticeInsideTheCircle) {
  const double s = 2 * kRadius;
  const float m = static_cast<float>(kRho * s * s * s);
  const sph::EmitterModel e = sph::make_emitter(sph::EmitterModel::Opening::circle, {5 * s, 0.0}, s,
                                                m, static_cast<float>(kRho));
  EXPECT_EQ(e.points.size(), 21u);
  for (const auto &q : e.points) EXPECT_LE(q.norm(), 2.5 * s * (1 + 1e-9));
  const double per_length = e.points.size() * m / e.layer_spacing;
  std::printf("  %zu points, layer spacing %.4g s, %.6g kg/m per unit length (rho A %.6g)\n",
              e.points.size(), e.layer_spacing / s, per_length, kRho * e.area);
  EXPECT_NEAR(per_length, kRho * e.area, 1e-6 * kRho * e.area);
  const sph::EmitterModel box = sph::make_emitter(sph::EmitterModel::Opening::box, {3 * s, 2 * s},
                                                  s, m, static_cast<float>(kRho));
  EXPECT_EQ(box.points.size(), 6u);
  EXPECT_NEAR(box.layer_spacing, s, 1e-9);
}

// Over 0.5 s (58 layers of 21 particles), the mass the nozzle puts out and the mass that passes
// 3 cm downstream are rho A v within 2 %: one layer more or less is 1.7 %.
TEST(Emitter, FixedNozzleFluxIsRhoAV) {
  auto world = driver::build_world(testing::load_text_world(jet_world("", ""), "jet_fixed"));
  const Flux f = measure(*world, 0.15, 0.65);
  const double expected = expected_flux();
  std::printf("  emitted %.5g kg/s, past the plane %.5g kg/s, rho A v %.5g kg/s\n", f.emitted,
              f.crossed, expected);
  EXPECT_NEAR(f.emitted, expected, 0.02 * expected);
  EXPECT_NEAR(f.crossed, expected, 0.02 * expected);
  EXPECT_GT(world->flow.state().removed, 0u);
}

// The nozzle rides a joint sideways at 0.3 m/s: the flux relative to it is the same, and the
// jet's particles keep the carriage's velocity.
TEST(Emitter, MovingNozzleFluxIsRhoAVAndTheJetKeepsItsVelocity) {
  const double speed = 0.3;
  auto world = driver::build_world(testing::load_text_world(
      jet_world("<link>carriage::nozzle</link>", carriage(speed)), "jet_moving"));
  const Flux f = measure(*world, 0.15, 0.65);
  const double expected = expected_flux();
  std::printf("  emitted %.5g kg/s, past the plane %.5g kg/s, rho A v %.5g kg/s, jet vx %.4g m/s\n",
              f.emitted, f.crossed, expected, f.mean_vx);
  EXPECT_NEAR(f.emitted, expected, 0.02 * expected);
  EXPECT_NEAR(f.crossed, expected, 0.02 * expected);
  EXPECT_NEAR(f.mean_vx, speed, 0.02 * speed);
}

// A still nozzle (a solid cylinder) 3 particle diameters over a plate, under gravity. Driven out
// of the nozzle for one layer spacing, the layers keep the flux rho A v and stay below the tip;
// emitted and left to the solver, the second layer, between the nozzle's wall and the first
// layer, was thrown sideways and the run diverged at 0.05 s.
TEST(Emitter, NozzleCloseOverAPlateRunsAndKeepsItsFlux) {
  const std::string world = R"(<?xml version="1.0"?>
<sdf version="1.9">
  <world name="nozzle">
    <gravity>0 0 -9.81</gravity>
    <model name="rig">
      <static>true</static>
      <link name="rig">
        <collision name="plate"><pose>0 0 -0.002 0 0 0</pose>
          <geometry><box><size>0.03 0.03 0.004</size></box></geometry></collision>
        <collision name="nozzle"><pose>0 0 0.008 0 0 0</pose>
          <geometry><cylinder><radius>0.004</radius><length>0.01</length></cylinder></geometry>
        </collision>
      </link>
    </model>
    <plugin filename="hydrolink" name="hydrolink::Fluid">
      <particle_radius>0.0005</particle_radius>
      <fluid name="water">
        <viscosity>1e-3</viscosity>
        <emitter><pose>0 0 0.0025 3.14159265 0 0</pose><size>0.004</size><speed>0.02</speed>
        </emitter>
      </fluid>
    </plugin>
  </world>
</sdf>
)";
  auto w = driver::build_world(testing::load_text_world(world, "jet_nozzle"));
  double densest = 0.0;
  const driver::RunTotals totals =
      testing::run_in_memory(*w, 1.0, [&](const driver::World &, const sph::StepStats &s) {
        densest = std::max(densest, s.density_error);
      });
  const auto &p = w->fluid.particles();
  const double layer = 12 * p.mass[0];  // the opening holds 12 points
  const double emitted = double(p.size()) * p.mass[0];
  const double expected = kRho * std::numbers::pi / 4.0 * 0.004 * 0.004 * 0.02 * 1.0;
  double highest = 0.0, widest = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    highest = std::max(highest, double(p.x[i].z()));
    widest = std::max(widest, double(p.x[i].head<2>().norm()));
  }
  std::printf(
      "  %zu particles, %.4g kg emitted against rho A v t = %.4g kg (one layer: %.3g kg); "
      "mean density error at most %.3g %% in a step, %zu steps; highest particle %.3g mm, "
      "farthest from the axis %.3g mm\n",
      p.size(), emitted, expected, layer, 100 * densest, totals.steps, 1e3 * highest, 1e3 * widest);
  EXPECT_NEAR(emitted, expected, layer);  // the layers out so far: one more or less
  EXPECT_LT(densest, 0.01);               // the density solve holds the pile incompressible
  EXPECT_LT(highest, 0.003);              // nothing backs up past the nozzle's tip
  EXPECT_LT(widest, 0.015);               // or leaves the plate
}

// A free-floating nozzle (0.2 kg, no joint, zero gravity) is pushed back by its jet: its
// momentum and the fluid's add up to zero, as nothing else acts on either.
TEST(Emitter, JetPushesItsFreeNozzleBackAndMomentumIsConserved) {
  const std::string nozzle = R"(    <model name="free">
      <link name="nozzle">
        <inertial><mass>0.2</mass><inertia><ixx>1e-4</ixx><iyy>1e-4</iyy><izz>1e-4</izz></inertia></inertial>
      </link>
    </model>
)";
  auto world = driver::build_world(
      testing::load_text_world(jet_world("<link>free::nozzle</link>", nozzle), "jet_free"));
  testing::run_in_memory(*world, 0.2, {});
  ASSERT_EQ(world->flow.state().removed, 0u);  // all the jet's momentum is still in the fluid
  Vec3 fluid = Vec3::Zero();
  const auto &p = world->fluid.particles();
  for (std::size_t i = 0; i < p.size(); ++i) fluid += double(p.mass[i]) * p.v[i].cast<double>();
  std::vector<rigid::LinkState> links;
  world->rigid->read_links(links);
  const Vec3 body = 0.2 * links[0].linear_velocity;
  std::printf("  %zu particles: fluid momentum (%.4g, %.4g, %.4g) N s, nozzle (%.4g, %.4g, %.4g) "
              "N s; nozzle velocity %.4g m/s; |sum| %.2e N s\n",
              p.size(), fluid.x(), fluid.y(), fluid.z(), body.x(), body.y(), body.z(),
              links[0].linear_velocity.z(), (fluid + body).norm());
  EXPECT_GT(fluid.z(), 0.0);
  EXPECT_LT(body.z(), -0.5 * fluid.z());  // recoil, of the jet's size
  EXPECT_LT((fluid + body).norm(), 1e-3 * fluid.norm());
}

// Ids stay unique and below the next one to be given while the sink removes particles.
TEST(Emitter, IdsStayUniqueWhileParticlesEnterAndLeave) {
  auto world = driver::build_world(testing::load_text_world(jet_world("", ""), "jet_ids"));
  testing::run_in_memory(*world, 0.4, {});
  const auto &p = world->fluid.particles();
  const auto &flow = world->flow.state();
  ASSERT_GT(flow.removed, 0u);
  EXPECT_EQ(p.size(), flow.emitted - flow.removed);
  const std::set<std::int32_t> ids(p.id.begin(), p.id.end());
  EXPECT_EQ(ids.size(), p.size());
  EXPECT_LT(*ids.rbegin(), world->fluid.clock().next_id);
  EXPECT_EQ(world->fluid.clock().next_id, static_cast<std::int64_t>(flow.emitted));
}

// A block of water on a bare table, 0.1 m square and 2 cm thick (top face at z = 0), with
// `gravity` and `extra` static models.
std::string table_world(const std::string &gravity, const std::string &extra = "") {
  return fmt::format(R"(<?xml version="1.0"?>
<sdf version="1.9">
  <world name="table">
    <gravity>{}</gravity>
    <model name="table"><static>true</static><link name="top">
      <collision name="top"><pose>0 0 -0.01 0 0 0</pose>
        <geometry><box><size>0.1 0.1 0.02</size></box></geometry></collision></link></model>
{}    <plugin filename="hydrolink" name="hydrolink::Fluid">
      <particle_radius>0.005</particle_radius>
      <fluid name="water"><block><min>-0.03 -0.03 0</min><max>0.03 0.03 0.03</max></block></fluid>
    </plugin>
  </world>
</sdf>
)",
                     gravity, extra);
}

// The water spreads off the table's edges and falls; each particle is removed at the first step
// that starts with it below the floor (one kernel support under the table's lowest boundary
// particle), none earlier, and every one is counted.
TEST(EscapeFloor, WaterRunningOffATableIsRemovedOnceBelowEverything) {
  auto world = driver::build_world(testing::load_text_world(table_world("0 0 -9.81"), "table"));
  const auto &floor = world->flow.escape_floor();
  ASSERT_TRUE(floor.has_value());
  double lowest = 1e9;
  for (const Vec3f &x : world->boundary.view().x) lowest = std::min(lowest, double(x.z()));
  EXPECT_NEAR(floor->height, lowest - 4 * 0.005, 1e-6);
  const std::size_t start = world->fluid.particles().size();
  const Vec3 g = world->fluid.model().gravity.cast<double>();
  // id -> z and mechanical energy after the last step
  std::map<std::int32_t, std::pair<double, double>> last;
  std::size_t wrongly_removed = 0, removed = 0;
  double energy_removed = 0.0, energy_booked = 0.0;  // J
  testing::run_in_memory(*world, 0.4, [&](const driver::World &w, const sph::StepStats &) {
    const auto &p = w.fluid.particles();
    std::set<std::int32_t> present(p.id.begin(), p.id.end());
    for (const auto &[id, z_and_energy] : last)
      if (!present.count(id)) {
        ++removed;
        if (z_and_energy.first >= floor->height) ++wrongly_removed;
        energy_removed += z_and_energy.second;
      }
    energy_booked -= w.flow.flow_energy();
    last.clear();
    for (std::size_t i = 0; i < p.size(); ++i)
      last[p.id[i]] = {p.x[i].z(), sph::mechanical_energy(p, i, g)};
  });
  const auto &flow = world->flow.state();
  std::printf("  %zu of %zu particles fell below the floor at z = %.4f m and were removed, the "
              "first at t = %.3f s, taking %.6g J of mechanical energy (booked: %.6g J)\n",
              removed, start, floor->height, flow.first_escape_time, energy_removed,
              energy_booked);
  EXPECT_GT(removed, start / 10);
  EXPECT_EQ(wrongly_removed, 0u);
  EXPECT_EQ(flow.escaped, removed);
  EXPECT_EQ(flow.removed, removed);
  EXPECT_EQ(world->fluid.particles().size(), start - removed);
  EXPECT_LT(flow.first_escape.z(), floor->height);
  // The divergence watch's energy budget books what leaves exactly (double sums of the same
  // terms, in another order).
  EXPECT_NEAR(energy_booked, energy_removed, 1e-12 * removed);
}

TEST(EscapeFloor, NoneWhereTheWorldHasNoBottom) {
  const auto floor_of = [](const std::string &text, const char *name) {
    return driver::build_world(testing::load_text_world(text, name))->flow.escape_floor();
  };
  EXPECT_FALSE(floor_of(table_world("0 0 0"), "table_zero_g"));
  // A plane facing up is a bottom; one tilted is not.
  const auto plane = [](const char *normal) {
    return fmt::format(R"(    <model name="ground"><static>true</static><link name="l">
      <collision name="plane"><pose>0 0 -0.5 0 0 0</pose><geometry><plane><normal>{}</normal>
        <size>10 10</size></plane></geometry></collision></link></model>
)",
                       normal);
  };
  const auto flat = floor_of(table_world("0 0 -9.81", plane("0 0 1")), "table_ground");
  ASSERT_TRUE(flat);
  EXPECT_LT(flat->height, -0.5);
  EXPECT_FALSE(floor_of(table_world("0 0 -9.81", plane("0 0.6 0.8")), "table_tilted"));
  // Gravity along +x: "down" is +x, and the floor lies beyond the table's far edge.
  const auto sideways = floor_of(table_world("9.81 0 0"), "table_sideways");
  ASSERT_TRUE(sideways);
  EXPECT_NEAR(sideways->up.x(), -1.0, 1e-12);
  EXPECT_LT(sideways->height, -0.05);
}

// A 2 cm box released beside the table falls past everything. While it is above the floor its
// speed holds the CFL time step like any body's; once it is a kernel support below the floor,
// where no fluid can be, it no longer does, and the steps grow back to what the water needs.
TEST(EscapeFloor, ABodyFallenOffTheWorldNoLongerHoldsTheTimeStep) {
  const std::string box = testing::box_model("box", "0.1 0 0.05 0 0 0", {0.02, 0.02, 0.02}, 1000);
  auto world = driver::build_world(testing::load_text_world(table_world("0 0 -9.81", box),
                                                            "table_falling_box"));
  const auto &floor = world->flow.escape_floor();
  ASSERT_TRUE(floor.has_value());
  const double support = 4 * 0.005;
  int above = 0, gone = 0, held_while_above = 0, held_once_gone = 0;
  double last_dt = 0.0;
  testing::run_in_memory(*world, 0.6, [&](const driver::World &w, const sph::StepStats &s) {
    const double z = w.exchange.links[0].pose.translation().z();
    const float speed = w.boundary.view().max_speed;
    // The view was placed at the step's start, before the step's fall added g dt to the speed.
    const double v = w.exchange.links[0].linear_velocity.norm();
    if (z - 0.01 > floor->height) {
      if (v < 0.1) return;
      ++above;
      held_while_above += speed > 0.5 * v;
    } else if (z + 0.01 < floor->height - support) {
      ++gone;
      held_once_gone += speed > 0.0f;
      last_dt = s.dt;
    }
  });
  const double fall_speed = world->exchange.links[0].linear_velocity.norm();
  std::printf("  %d steps with the box above the floor, %d after it fell a support below; last "
              "step %.3g s, while the CFL step at the box's %.2f m/s would be %.3g s\n",
              above, gone, last_dt, fall_speed, 0.4 * 0.01 / fall_speed);
  ASSERT_GT(above, 0);
  ASSERT_GT(gone, 0);
  EXPECT_EQ(held_while_above, above);
  EXPECT_EQ(held_once_gone, 0);
  EXPECT_GT(last_dt, 2.0 * 0.4 * 0.01 / fall_speed);
}

}  // namespace
}  // namespace hydrolink

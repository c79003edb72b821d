// The amphibot crawls on dry ground by lateral undulation, as AmphiBot II does on its passive
// wheels: each module slides easily along its axis (<mu> 0.1 along <fdir1> = its x) and hardly
// sideways (<mu2> 1.0), so the travelling wave that swims it forward in water pushes it
// forward on ground too. With the same friction in every direction (the low or the high one)
// the wave only wiggles it in place: the anisotropy is what makes it crawl. Pushed without the
// wave, the modules slide along their axis and hold across it.
//
// Only the rigid side runs here (gz-physics/DART and the TravellingWave controller, as
// coupling::advance_rigid steps them in a coupled world); the fluid block the world format asks
// for sits in a cup out of the robot's way and is never stepped.
#include "body_worlds.hpp"

#include "hydrolink/coupling/exchange.hpp"
#include "hydrolink/rigid/factory.hpp"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

namespace hydrolink::testing {
namespace {

constexpr double kBodyLength = 0.552;  // m, models/amphibot
constexpr double kFrequency = 1.0;     // Hz, the wave of worlds/amphibot_forward.sdf
constexpr double kSteady = 1.0;        // s, start_time + ramp_time
constexpr int kCycles = 4;

// Flat ground (top face at z = 0) with the amphibot resting on it, heading +x, driven by the
// wave of worlds/amphibot_forward.sdf.
scene::WorldConfig ground_world() {
  return load_text_world(fmt::format(
                             R"(<?xml version="1.0"?>
<sdf version="1.9">
  <world name="crawl">
    <gravity>0 0 -9.81</gravity>
    <physics type="dart"><max_step_size>0.001</max_step_size></physics>
    <model name="ground"><static>true</static><link name="l">
      <collision name="top"><pose>0 0 -0.025 0 0 0</pose>
        <geometry><box><size>6 3 0.05</size></box></geometry></collision></link></model>
    <include>
      <uri>{}/models/amphibot</uri>
      <pose>0 0 0.025 0 0 0</pose>
      <plugin filename="hydrolink" name="hydrolink::TravellingWave">
        <amplitude>0.4</amplitude> <frequency>{}</frequency> <wave_number>1.0</wave_number>
        <start_time>0.2</start_time> <ramp_time>0.8</ramp_time> <kp>2.0</kp> <kd>0.02</kd>
      </plugin>
    </include>
    <plugin filename="hydrolink" name="hydrolink::Fluid">
      <particle_radius>0.01</particle_radius>
      <fluid name="water"><block><min>2 1 0</min><max>2.1 1.1 0.1</max></block></fluid>
    </plugin>
  </world>
</sdf>
)",
                             HYDROLINK_SOURCE_DIR, kFrequency),
                         "crawl");
}

struct Crawl {
  double speed = 0.0;   // body lengths per cycle along the initial heading
  double course = 0.0;  // degrees between the displacement and the initial heading
};

// Runs the rigid side alone for kCycles after the start-up; `surface` replaces every link
// collision's surface when given.
Crawl crawl(const char *name, const scene::Surface *surface = nullptr) {
  scene::WorldConfig config = ground_world();
  if (surface)
    for (scene::Link &l : config.links)
      for (scene::Collision &c : l.collisions) c.surface = *surface;
  auto rigid = rigid::make_rigid_world(config);
  control::Controllers controllers(config);
  coupling::Exchange state;
  state.wrenches.assign(config.links.size(), rigid::Wrench{});
  const coupling::RigidSide side{rigid.get(), &controllers};
  const auto head = [&] {
    rigid->read_links(state.links);
    return Vec3(state.links.front().center_of_mass);
  };
  constexpr double kDt = 0.01;
  const auto run_to = [&](double t) {
    while (rigid->time() < t - 1e-9) coupling::advance_rigid(side, kDt, state);
  };
  run_to(kSteady);
  const Vec3 start = head();
  run_to(kSteady + kCycles / kFrequency);
  const Vec3 d = head() - start;
  Crawl out;
  out.speed = d.x() / kBodyLength / kCycles;
  out.course = std::atan2(std::abs(d.y()), d.x()) * 180 / std::numbers::pi;
  std::printf(
      "  %s: head moved (%.4f, %.4f) m in %d cycles: %.3f body lengths per cycle (%.3f m/s), "
      "course %.1f deg off the heading\n",
      name, d.x(), d.y(), kCycles, out.speed, out.speed * kBodyLength * kFrequency, out.course);
  return out;
}

// The modules alone, joints free: pushed along their axis with half their weight they slide with
// Coulomb's acceleration for mu 0.1, g (0.5 - 0.1); pushed as hard across it they hold (mu2 1.0).
TEST(Crawling, ModulesSlideAlongTheirAxisAndHoldAcrossIt) {
  const scene::WorldConfig config = ground_world();
  constexpr double kPush = 0.5, kTime = 0.3, kGravity = 9.81;  // of the weight; s; m/s^2
  const auto pushed = [&](const Vec3 &direction) {
    auto rigid = rigid::make_rigid_world(config);
    std::vector<rigid::Wrench> wrenches;
    for (const scene::Link &l : config.links)
      wrenches.push_back({kPush * l.mass * kGravity * direction, Vec3::Zero()});
    std::vector<rigid::LinkState> links;
    rigid->read_links(links);
    const Vec3 start = links.front().center_of_mass;
    while (rigid->time() < kTime - 1e-9) rigid->step(rigid->max_step(), wrenches, {});
    rigid->read_links(links);
    return Vec3(links.front().center_of_mass - start);
  };
  const Vec3 along = pushed(Vec3::UnitX()), across = pushed(Vec3::UnitY());
  const double expected = kGravity * (kPush - 0.1);
  const double measured = 2.0 * along.x() / (kTime * kTime);
  std::printf("  pushed along with half the weight: a = %.3f m/s^2 (Coulomb with mu 0.1: %.3f); "
              "across: moved %.2e m in %.1f s\n",
              measured, expected, across.norm(), kTime);
  EXPECT_NEAR(measured, expected, 0.03 * expected);
  EXPECT_LT(across.norm(), 1e-3);
}

TEST(Crawling, AnisotropicFrictionCrawlsForwardAndIsotropicDoesNot) {
  const Crawl wheels = crawl("model friction (mu 0.1 along, mu2 1.0 across)");
  scene::Surface low, high;
  low.mu = low.mu2 = 0.1;
  high.mu = high.mu2 = 1.0;
  const Crawl slippery = crawl("isotropic mu 0.1", &low);
  const Crawl sticky = crawl("isotropic mu 1.0", &high);
  EXPECT_GE(wheels.speed, 0.05);
  EXPECT_LE(wheels.course, 20.0);
  EXPECT_LT(std::abs(slippery.speed), wheels.speed / 3);
  EXPECT_LT(std::abs(sticky.speed), wheels.speed / 3);
}

}  // namespace
}  // namespace hydrolink::testing

// Elastic solids carried by moving links (coupling/solid_carriage.hpp): the particles inside an
// <attach> region with a <link> move with that link, and what the solid does to them goes to the
// link's wrench. With no gravity and nothing else acting, the link and the solid together keep
// their momentum while a swinging beam drags the link about; on a joint that lifts it at a
// steady speed, the drive carries the solid's weight besides the link's.
#include "body_worlds.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

namespace hydrolink {
namespace {

constexpr double kRadius = 0.005, kLinkMass = 0.2, kLinkSide = 0.04;

// A cube link of side 4 cm at `link_pose` ("x y z r p y"), free or on `joint`, wearing solid
// `solid` (a <solid> element's children); no fluid.
std::string carrying_world(const std::string &gravity, const std::string &link_pose,
                           const std::string &joint, const std::string &solid) {
  const double inertia = kLinkMass * kLinkSide * kLinkSide / 6.0;
  return fmt::format(
      R"(<?xml version="1.0"?>
<sdf version="1.9"><world name="carried">
  <gravity>{0}</gravity>
  <model name="hub"><pose>{1}</pose>
    <link name="link">
      <inertial><mass>{2}</mass><inertia><ixx>{3}</ixx><iyy>{3}</iyy><izz>{3}</izz></inertia>
      </inertial>
      <collision name="shape"><geometry><box><size>{4} {4} {4}</size></box></geometry></collision>
    </link>
    {5}
  </model>
  <plugin filename="hydrolink" name="hydrolink::Fluid">
    <particle_radius>{6}</particle_radius>
    <solid name="solid"><young_modulus>1e6</young_modulus>{7}</solid>
  </plugin></world></sdf>
)",
      gravity, link_pose, kLinkMass, inertia, kLinkSide, joint, kRadius, solid);
}

struct Momentum {
  Eigen::Vector3d linear = Eigen::Vector3d::Zero();   // kg m/s
  Eigen::Vector3d angular = Eigen::Vector3d::Zero();  // kg m^2/s, about the world origin
};

// Of the link (its carried particles included: they are part of it for the rigid engine) and of
// the solid's free particles.
Momentum total_momentum(const driver::World &w) {
  Momentum p;
  const sph::ElasticSolids &s = w.solids;
  for (std::size_t i = 0; i < s.size(); ++i)
    if (!s.held()[i]) {
      p.linear += s.mass(i) * s.v()[i];
      p.angular += s.mass(i) * s.x()[i].cross(s.v()[i]);
    }
  const rigid::LinkState l = testing::link_state(w, 0);
  const scene::Link &loaded = w.carriage.loaded_links().at(0);
  const Eigen::Matrix3d axes = l.pose.linear();
  p.linear += loaded.mass * l.linear_velocity;
  p.angular += axes * loaded.inertia * axes.transpose() * l.angular_velocity +
               loaded.mass * l.center_of_mass.cross(l.linear_velocity);
  return p;
}

// A free cube link in zero gravity wears a rubber beam (3 x 3 cm, 12 cm beyond the link),
// whose root (the 4 cm inside the link) it carries; the free part starts moving sideways at
// 0.5 m/s. The beam swings and pulls the link along: after 0.3 s the link moves at more than a
// quarter of the common speed, while the total momentum stays what it was within 1e-4 of it
// (the solve's tolerance), and the angular momentum within 1 % (the carried particles' reaction
// is taken where they were at each step's start).
TEST(SolidAttachment, ACarriedBeamAndItsLinkKeepTheirMomentum) {
  const std::string solid =
      "<shape><pose>0 0 0 0 0 0</pose><geometry><box><size>0.04 0.03 0.03</size></box>"
      "</geometry></shape>"
      "<shape><pose>0.08 0 0 0 0 0</pose><geometry><box><size>0.12 0.03 0.03</size></box>"
      "</geometry><velocity>0 0 0.5</velocity></shape>"
      "<attach><link>hub::link</link><geometry><box><size>0.04 0.04 0.04</size></box>"
      "</geometry></attach>";
  auto world = driver::build_world(
      testing::load_text_world(carrying_world("0 0 0", "0 0 0 0 0 0", "", solid), "free_hub"));
  const Momentum start = total_momentum(*world);
  double mass = kLinkMass;
  for (std::size_t i = 0; i < world->solids.size(); ++i) mass += world->solids.mass(i);
  double linear_drift = 0.0, angular_drift = 0.0;
  testing::run_in_memory(*world, 0.3, [&](const driver::World &w, const sph::StepStats &) {
    const Momentum p = total_momentum(w);
    linear_drift = std::max(linear_drift, (p.linear - start.linear).norm());
    angular_drift = std::max(angular_drift, (p.angular - start.angular).norm());
  });
  const double link_speed = testing::link_state(*world, 0).linear_velocity.z();
  const double common = start.linear.norm() / mass;
  std::printf(
      "  momentum %.4g kg m/s, drift at most %.2g of it; angular %.4g kg m^2/s, drift at most "
      "%.2g of it; link at %.3f m/s after 0.3 s (common speed %.3f m/s)\n",
      start.linear.norm(), linear_drift / start.linear.norm(), start.angular.norm(),
      angular_drift / start.angular.norm(), link_speed, common);
  EXPECT_LT(linear_drift, 1e-4 * start.linear.norm());
  EXPECT_LT(angular_drift, 1e-2 * start.angular.norm());
  EXPECT_GT(std::abs(link_speed), 0.25 * common);
}

// The link sits on a vertical prismatic joint whose velocity drive lifts it at 5 cm/s; a rubber
// cube of side 4 cm hangs from it, its top centimetre carried (the region given in the link's
// frame). At the steady speed the drive's effort is the weight of link and cube together,
// within 2 % (without the cube's reaction it would be the link's alone, 45 % less), and the
// cube rises with the link, its centre within a millimetre of the link's rise.
TEST(SolidAttachment, TheLinkCarriesTheWeightOfTheSolidItWears) {
  const std::string joint =
      "<joint name=\"lift\" type=\"prismatic\"><parent>world</parent><child>link</child>"
      "<axis><xyz>0 0 1</xyz><limit><lower>-1</lower><upper>1</upper><effort>100</effort>"
      "</limit></axis></joint>"
      "<plugin filename=\"hydrolink\" name=\"hydrolink::JointVelocity\">"
      "<joint name=\"lift\"><velocity>0.1</velocity><kp>100</kp></joint></plugin>";
  const std::string solid =
      "<shape><pose>0 0 0.26 0 0 0</pose><geometry><box><size>0.04 0.04 0.04</size></box>"
      "</geometry></shape>"
      "<attach><link>hub::link</link><pose>0 0 -0.025 0 0 0</pose><geometry><box>"
      "<size>0.05 0.05 0.01</size></box></geometry></attach>";
  auto world = driver::build_world(testing::load_text_world(
      carrying_world("0 0 -9.81", "0 0 0.3 0 0 0", joint, solid), "lifted_hub"));
  double solid_mass = 0.0;
  const auto centre = [&] {
    Eigen::Vector3d c = Eigen::Vector3d::Zero();
    for (std::size_t i = 0; i < world->solids.size(); ++i)
      c += world->solids.mass(i) * world->solids.x()[i];
    return Eigen::Vector3d(c / solid_mass);
  };
  for (std::size_t i = 0; i < world->solids.size(); ++i) solid_mass += world->solids.mass(i);
  const Eigen::Vector3d solid_start = centre();
  const double link_start = testing::link_state(*world, 0).center_of_mass.z();
  double effort = 0.0, time = 0.0, longest = 0.0;
  const driver::RunTotals totals =
      testing::run_in_memory(*world, 1.0, [&](const driver::World &w, const sph::StepStats &s) {
        longest = std::max(longest, s.dt);
        if (w.fluid.time() <= 0.6) return;
        effort += s.dt * w.exchange.efforts.at(0);
        time += s.dt;
      });
  effort /= time;
  const double weight = (kLinkMass + solid_mass) * 9.81;
  const double link_rise = testing::link_state(*world, 0).center_of_mass.z() - link_start;
  const double solid_rise = centre().z() - solid_start.z();
  std::printf(
      "  mean effort over 0.6-1 s %.4f N, weight of link and cube %.4f N (%+.2f %%); link rose "
      "%.2f mm, cube %.2f mm; time step bound %.3g s\n",
      effort, weight, 100.0 * (effort / weight - 1.0), 1e3 * link_rise, 1e3 * solid_rise,
      world->carriage.max_time_step());
  // The bound decided the steps, and summary.json says so.
  EXPECT_LE(longest, world->carriage.max_time_step() * (1.0 + 1e-6));
  EXPECT_GT(totals.limited_by[static_cast<std::size_t>(sph::TimeStepBound::solids)], 0);
  EXPECT_NEAR(effort, weight, 0.02 * weight);
  EXPECT_NEAR(solid_rise, link_rise, 1e-3);
  EXPECT_GT(link_rise, 0.02);
}

}  // namespace
}  // namespace hydrolink

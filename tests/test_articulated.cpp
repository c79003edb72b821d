// Articulated bodies in the fluid: a paddle hanging from an anchor (fixed to the world) by a
// revolute joint swings in a tank of water and, as a control, in the same tank without water.
// In air nothing damps the swing but the rigid integrator; in water the paddle moves broadside
// and loses its energy to drag and to the waves and eddies it makes, so its amplitude must decay
// much faster. The bounds: in air the rigid pendulum's quarter period and no loss; in water at
// least the quarter period that buoyancy alone gives, a return past the vertical (drag at
// Re ~ 1e4 cannot stop it), and at most 70 % of the amplitude air keeps after 1 s (a Morison
// model with a plate's smallest drag coefficient, 1.2, keeps 50-60 %). The amplitude has no
// lower bound beyond that return: with the default XSPH smoothing the water keeps far less than
// a Morison model with Cd = 8 does (12-17 %).
#include "body_worlds.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <vector>

namespace hydrolink {
namespace {

using testing::TankSpec;

constexpr double kTheta0 = 0.5;                   // rad, release angle
constexpr double kDensity = 2000;                 // kg/m^3, of the paddle
constexpr double kRun = 2.0;                      // s
const Eigen::Vector3d kPaddle(0.02, 0.08, 0.06);  // thin along the swing (x), broad along y
const Eigen::Vector3d kHinge(0.1, 0.1, 0.145);    // above the water; the axis is y
constexpr double kArm = 0.085;                    // hinge to paddle centre

TankSpec tank() {
  TankSpec t;  // 0.2 x 0.2 m, particle radius 5 mm
  t.depth = 0.12;
  return t;
}

// The anchor, a 2 cm cube at the hinge, is fixed to the world; the paddle's link frame is on
// the hinge, its box kArm below on a (massless, invisible) rod, turned by kTheta0 about y.
std::string pendulum() {
  const double m = kDensity * kPaddle.prod();
  const Eigen::Vector3d s2 = kPaddle.cwiseProduct(kPaddle);
  const Eigen::Vector3d inertia =
      m / 12.0 * Eigen::Vector3d(s2.y() + s2.z(), s2.x() + s2.z(), s2.x() + s2.y());
  return fmt::format(
      "    <model name=\"pendulum\"><pose>{0} {1} {2} 0 0 0</pose>\n"
      "      <link name=\"anchor\">\n"
      "        <inertial><mass>0.1</mass><inertia><ixx>1e-5</ixx><iyy>1e-5</iyy><izz>1e-5</izz>"
      "</inertia></inertial>\n"
      "        <collision name=\"block\"><geometry><box><size>0.02 0.02 0.02</size></box>"
      "</geometry></collision>\n"
      "      </link>\n"
      "      <link name=\"paddle\"><pose>0 0 0 0 {3} 0</pose>\n"
      "        <inertial><pose>0 0 {4} 0 0 0</pose><mass>{5}</mass><inertia><ixx>{6}</ixx>"
      "<iyy>{7}</iyy><izz>{8}</izz></inertia></inertial>\n"
      "        <collision name=\"blade\"><pose>0 0 {4} 0 0 0</pose><geometry><box>"
      "<size>{9} {10} {11}</size></box></geometry></collision>\n"
      "      </link>\n"
      "      <joint name=\"hold\" type=\"fixed\"><parent>world</parent><child>anchor</child>"
      "</joint>\n"
      "      <joint name=\"hinge\" type=\"revolute\"><parent>anchor</parent><child>paddle</child>"
      "<axis><xyz>0 1 0</xyz></axis></joint>\n"
      "    </model>\n",
      kHinge.x(), kHinge.y(), kHinge.z(), kTheta0, -kArm, m, inertia.x(), inertia.y(), inertia.z(),
      kPaddle.x(), kPaddle.y(), kPaddle.z());
}

// The same tank with its water replaced by one 2 cm cube of it in a corner, far from the
// paddle (the plugin needs a fluid).
std::string without_water(std::string world) {
  const auto begin = world.find("<block>"), end = world.find("</block>");
  return world.replace(begin, end + 8 - begin,
                       "<block><min>0 0 0</min><max>0.02 0.02 0.02</max></block>");
}

struct Swing {
  std::vector<double> peaks;             // |theta| of each half swing (between zero crossings), rad
  double late = 0.0;                     // largest |theta| over the second half of the run
  double first_crossing = std::nan("");  // s; NaN: it never swung back past the vertical
  std::size_t particles = 0;
};

Swing swing(const std::string &text, const std::string &name) {
  auto world = driver::build_world(testing::load_text_world(text, name));
  Swing out;
  out.particles = world->fluid.particles().size();
  double previous = kTheta0, peak = 0.0;
  bool finite = true;
  testing::run_in_memory(*world, kRun, [&](const driver::World &w, const sph::StepStats &) {
    const rigid::LinkState anchor = testing::link_state(w, 0), paddle = testing::link_state(w, 1);
    const Eigen::Matrix3d r = anchor.pose.linear().transpose() * paddle.pose.linear();
    const double theta = std::atan2(r(0, 2), r(2, 2));  // about y
    finite = finite && std::isfinite(theta);
    if ((theta < 0) != (previous < 0)) {
      if (out.peaks.empty()) out.first_crossing = w.fluid.time();
      out.peaks.push_back(peak);
      peak = 0.0;
    }
    peak = std::max(peak, std::abs(theta));
    if (w.fluid.time() > kRun / 2) out.late = std::max(out.late, std::abs(theta));
    previous = theta;
  });
  out.peaks.push_back(peak);  // the last, maybe unfinished, half swing
  EXPECT_TRUE(finite) << name;
  return out;
}

void print(const char *what, const Swing &s) {
  std::printf("  %s (%zu fluid particles): first zero crossing at %.3f s, half-swing peaks", what,
              s.particles, s.first_crossing);
  for (const double p : s.peaks) std::printf(" %.3f", p);
  std::printf(" rad; largest |theta| after %.1f s: %.3f rad (%.0f %% of the release angle)\n",
              kRun / 2, s.late, 100 * s.late / kTheta0);
}

// Quarter period of the paddle as a rigid pendulum swinging from kTheta0 under gravity g:
// sqrt(I / (m g a)) K(sin(theta0 / 2)), I about the hinge.
double quarter_period(double g) {
  const Eigen::Vector3d s2 = kPaddle.cwiseProduct(kPaddle);
  const double length = ((s2.x() + s2.z()) / 12.0 + kArm * kArm) / kArm;  // I / (m a)
  const double k2 = std::pow(std::sin(kTheta0 / 2), 2);
  const double elliptic_k = std::numbers::pi / 2 * (1 + k2 / 4 + 9 * k2 * k2 / 64);
  return std::sqrt(length / g) * elliptic_k;
}

TEST(Articulated, WaterDampsASwingingPaddle) {
  const std::string world = testing::tank_world(tank(), pendulum());
  const Swing air = swing(without_water(world), "paddle_air");
  print("air", air);
  const Swing water = swing(world, "paddle_water");
  print("water", water);
  const double quarter = quarter_period(9.81);
  std::printf("  rigid pendulum: quarter period %.3f s in air, %.3f s with buoyancy alone\n",
              quarter, quarter_period(9.81 * (1 - 1000 / kDensity)));

  // In air: the rigid pendulum's quarter period (within two fluid steps of 5 ms), and no loss.
  EXPECT_NEAR(air.first_crossing, quarter, 0.01);
  EXPECT_GT(air.late, 0.95 * kTheta0);
  // In water, buoyancy halves the net weight: the swing back takes at least sqrt(2) times
  // longer; added mass and drag only slow it further.
  EXPECT_GT(water.first_crossing, quarter_period(9.81 * (1 - 1000 / kDensity)));
  // At Re ~ 1e4 the damping is drag, quadratic in speed: it slows the return but cannot stop
  // it short of the vertical (creeping back without overshoot would take a fluid thousands of
  // times more viscous than water). So the paddle swings past the vertical at least once.
  EXPECT_GE(water.peaks.size(), 2u);
  // A flat plate moving broadside has Cd >= 1.2 (steady flow; more at these small
  // Keulegan-Carpenter numbers, KC ~ 4): a Morison model of this paddle (drag on the blade,
  // its added mass, buoyancy) keeps 50-60 % of the amplitude after 1 s. Air keeps all of it.
  EXPECT_LT(water.late, 0.7 * air.late);
}

}  // namespace
}  // namespace hydrolink

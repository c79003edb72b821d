// Joint control: the travelling wave's targets and PD efforts, the joint velocity and trajectory
// controllers, their default gains from the joint's inertia, the controllers' effort limits, and
// how the plugin element inside a model is read and refused.
#include "body_worlds.hpp"

#include "hydrolink/control/controllers.hpp"
#include "hydrolink/control/joint_inertia.hpp"
#include "hydrolink/control/joint_plugin.hpp"
#include "hydrolink/control/joint_velocity.hpp"
#include "hydrolink/control/trajectory.hpp"
#include "hydrolink/control/travelling_wave.hpp"
#include "hydrolink/input_error.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

namespace hydrolink {
namespace {

constexpr double kPi = std::numbers::pi;

control::TravellingWaveParams wave() {
  control::TravellingWaveParams p;
  p.amplitude = 0.3;
  p.frequency = 2.0;
  p.wave_number = 1.5;
  p.bias = 0.1;
  p.start_time = 0.5;
  p.ramp_time = 1.0;
  p.gains = {3.0, 0.1};
  return p;
}

TEST(TravellingWave, TargetIsTheRampedWavePlusBias) {
  const control::TravellingWave w(wave(), 7);
  EXPECT_EQ(w.target(3, 0.2), 0.0);  // before start_time
  for (int i = 0; i < 7; ++i) {
    const double t = 2.3;  // after the ramp
    const double expected = 0.3 * std::sin(2 * kPi * 2.0 * (t - 0.5) - 2 * kPi * 1.5 * i / 7) + 0.1;
    EXPECT_NEAR(w.target(i, t), expected, 1e-12) << "joint " << i;
  }
  // Half way up the ramp everything is halved.
  const double t = 1.0;
  EXPECT_NEAR(w.target(2, t),
              0.5 * (0.3 * std::sin(2 * kPi * 2.0 * 0.5 - 2 * kPi * 1.5 * 2 / 7) + 0.1), 1e-12);
}

TEST(TravellingWave, RateIsTheTimeDerivative) {
  const control::TravellingWave w(wave(), 7);
  for (double t : {0.8, 1.2, 1.9, 3.1}) {
    const double h = 1e-6;
    const double numeric = (w.target(4, t + h) - w.target(4, t - h)) / (2 * h);
    EXPECT_NEAR(w.target_rate(4, t), numeric, 1e-6) << "t = " << t;
  }
}

TEST(TravellingWave, WaveTravelsFromHeadToTail) {
  // Joint i + 1 reaches the phase joint i had a time 1 / (f N / k) earlier.
  const control::TravellingWave w(wave(), 7);
  const double lag = 1.5 / (2.0 * 7);
  EXPECT_NEAR(w.target(3, 2.0 + lag), w.target(2, 2.0), 1e-12);
}

TEST(TravellingWave, CommandIsPdTrackingWithTheTargetAsSetpoint) {
  control::TravellingWave w(wave(), 2);
  const std::vector<control::JointState> state{{0.05, 0.4}, {-0.02, 0.0}};
  std::vector<control::JointCommand> out(2);
  w.command(2.0, state, out);
  for (int i = 0; i < 2; ++i) {
    EXPECT_EQ(out[i].setpoint, w.target(i, 2.0));
    EXPECT_NEAR(out[i].effort,
                3.0 * (w.target(i, 2.0) - state[i].position) +
                    0.1 * (w.target_rate(i, 2.0) - state[i].velocity),
                1e-12);
  }
}

// --- Trajectories -------------------------------------------------------------------------------

const std::vector<double> kTimes{0.5, 1.0, 1.6, 2.0}, kPositions{0.0, 0.2, 0.1, 0.1};

TEST(Trajectory, LinearRunsStraightBetweenWaypointsAndHoldsOutside) {
  const control::Trajectory path(kTimes, kPositions, control::Interpolation::linear);
  EXPECT_EQ(path.position(0.1), 0.0);
  EXPECT_EQ(path.velocity(0.1), 0.0);
  EXPECT_NEAR(path.position(0.75), 0.1, 1e-15);
  EXPECT_NEAR(path.velocity(0.75), 0.4, 1e-12);
  EXPECT_NEAR(path.position(1.3), 0.15, 1e-15);
  EXPECT_NEAR(path.velocity(1.3), -0.1 / 0.6, 1e-12);
  EXPECT_EQ(path.position(2.5), 0.1);
  EXPECT_EQ(path.velocity(2.5), 0.0);
}

TEST(Trajectory, CubicPassesEveryWaypointSmoothlyWithoutOvershoot) {
  const control::Trajectory path(kTimes, kPositions, control::Interpolation::cubic);
  for (std::size_t k = 0; k < kTimes.size(); ++k)
    EXPECT_NEAR(path.position(kTimes[k]), kPositions[k], 1e-15) << "waypoint " << k;
  // At rest at both ends; 0.2 at t = 1 is a maximum, so the path stops there too.
  EXPECT_EQ(path.velocity(0.5), 0.0);
  EXPECT_NEAR(path.velocity(1.0), 0.0, 1e-15);
  EXPECT_NEAR(path.velocity(2.0 - 1e-12), 0.0, 1e-9);
  double lowest = 1.0, highest = -1.0, worst_rate = 0.0, worst_jump = 0.0;
  for (double t = 0.4; t < 2.1; t += 1e-3) {
    lowest = std::min(lowest, path.position(t));
    highest = std::max(highest, path.position(t));
    const double h = 1e-7;
    const double numeric = (path.position(t + h) - path.position(t - h)) / (2 * h);
    worst_rate = std::max(worst_rate, std::abs(path.velocity(t) - numeric));
  }
  for (const double t : kTimes)  // C1: no jump in velocity across a waypoint
    worst_jump = std::max(worst_jump, std::abs(path.velocity(t + 1e-9) - path.velocity(t - 1e-9)));
  std::printf("  cubic path: range [%.6f, %.6f], |rate - d/dt| <= %.2e, velocity jump <= %.2e\n",
              lowest, highest, worst_rate, worst_jump);
  EXPECT_GE(lowest, 0.0);  // within the waypoints' range: no overshoot
  EXPECT_LE(highest, 0.2);
  EXPECT_LT(worst_rate, 1e-6);
  EXPECT_LT(worst_jump, 1e-6);
  // Between 0.2 and 0.1 (monotone data) it descends monotonically.
  for (double t = 1.0; t < 1.6; t += 1e-3) EXPECT_LE(path.velocity(t), 1e-12) << t;
}

TEST(Trajectory, OneWaypointHoldsIt) {
  const control::Trajectory path({1.0}, {0.3}, control::Interpolation::cubic);
  EXPECT_EQ(path.position(0.0), 0.3);
  EXPECT_EQ(path.position(5.0), 0.3);
  EXPECT_EQ(path.velocity(1.0), 0.0);
}

// --- Joint velocity -----------------------------------------------------------------------------

TEST(JointVelocity, CommandIsAProportionalSpeedLoopOnTheRampedVelocity) {
  control::JointVelocity c(control::Ramp{0.5, 0.2}, {{"yaw", 1, 2.0, 0.3}});
  const std::vector<control::JointState> state{{0.0, 0.0}, {1.0, 0.4}};
  std::vector<control::JointCommand> out(2);
  c.command(0.3, state, out);  // before the start: hold still
  EXPECT_EQ(out[1].setpoint, 0.0);
  EXPECT_NEAR(out[1].effort, 0.3 * -0.4, 1e-15);
  c.command(0.6, state, out);  // half way up the ramp
  EXPECT_NEAR(out[1].setpoint, 1.0, 1e-12);
  EXPECT_NEAR(out[1].effort, 0.3 * (1.0 - 0.4), 1e-12);
  c.command(1.0, state, out);
  EXPECT_EQ(out[1].setpoint, 2.0);
  EXPECT_EQ(out[0].effort, 0.0);  // not named: left alone
  EXPECT_TRUE(std::isnan(out[0].setpoint));
}

// --- Effective inertia and default gains --------------------------------------------------------

// A link of a model held by the world through a joint: a box of `size` and `density` whose
// centre is `arm` from the joint along x, at (0.1, 0.1, 0.15) above a 2 cm cube of water.
struct HeldLink {
  std::string type = "revolute";  // or prismatic
  Eigen::Vector3d size{0.06, 0.02, 0.01};
  double density = 800.0;
  double arm = 0.02;  // m
  double mass() const { return density * size.prod(); }
  // About the joint's vertical axis (revolute) or along it (prismatic).
  double inertia() const {
    if (type == "prismatic") return mass();
    return mass() * (size.x() * size.x() + size.y() * size.y()) / 12.0 + mass() * arm * arm;
  }
};

std::string held_world(const HeldLink &l, const std::string &joint_extra,
                       const std::string &plugin) {
  testing::TankSpec t;
  t.fluids =
      "<fluid name=\"water\"><block><min>0 0 0</min><max>0.02 0.02 0.02</max></block>"
      "</fluid>";
  const std::string axis = l.type == "prismatic" ? "1 0 0" : "0 0 1";
  const std::string joint = fmt::format(
      "      <joint name=\"drive\" type=\"{}\"><parent>world</parent><child>link</child>\n"
      "        <pose>{} 0 0 0 0 0</pose><axis><xyz>{}</xyz>{}</axis>\n"
      "      </joint>\n{}",
      l.type, -l.arm, axis, joint_extra, plugin);
  return testing::tank_world(
      t, testing::box_model("arm", fmt::format("{} 0.1 0.15 0 0 0", 0.1 + l.arm), l.size, l.density,
                            joint));
}

TEST(JointInertia, IsTheMovedSideAboutTheAxisOrItsReducedInertiaWhenTheModelFloats) {
  HeldLink l;
  const scene::WorldConfig held = testing::load_text_world(held_world(l, "", ""), "inertia_held");
  EXPECT_NEAR(control::effective_inertia(held, 0), l.inertia(), 1e-12 * l.inertia());
  l.type = "prismatic";
  const scene::WorldConfig slide = testing::load_text_world(held_world(l, "", ""), "inertia_slide");
  EXPECT_NEAR(control::effective_inertia(slide, 0), l.mass(), 1e-12);

  // The floating chain: tail and fin (welded, 3 cm further out) against the 4 x 2 x 2 cm base
  // 5 cm from the joint, all about the joint's z axis.
  const scene::WorldConfig chain =
      testing::load_text_world(testing::chain_world(""), "inertia_chain");
  const double base_mass = 600.0 * 0.04 * 0.02 * 0.02;
  const double base = base_mass * (0.04 * 0.04 + 0.02 * 0.02) / 12.0 + base_mass * 0.05 * 0.05;
  const double tail = 1e-6 + (1e-6 + 0.01 * 0.03 * 0.03);
  EXPECT_NEAR(control::effective_inertia(chain, 0), tail * base / (tail + base), 1e-15);
}

// A turntable on a joint held by the world, driven at 3 rad/s with the default gain. With no
// load it reaches the speed; with a joint damping c equal to the gain, the proportional loop
// settles where kp (v - q') = c q', at half the speed.
TEST(JointVelocity, ReachesItsSpeedAndLosesToAJointDampingAsAProportionalLoopDoes) {
  const HeldLink l;
  const std::string plugin =
      "      <plugin filename=\"hydrolink\" name=\"hydrolink::JointVelocity\">\n"
      "        <joint name=\"drive\"><velocity>3.0</velocity></joint>\n"
      "      </plugin>\n";
  const double kp = control::default_velocity_gain(l.inertia(), 0.001);
  for (const double c : {0.0, kp}) {
    const std::string damping = fmt::format("<dynamics><damping>{}</damping></dynamics>", c);
    auto world = driver::build_world(testing::load_text_world(
        held_world(l, damping, plugin), c == 0 ? "velocity_free" : "velocity_damped"));
    testing::run_in_memory(*world, 0.6, {});
    std::vector<rigid::JointState> joints;
    world->rigid->read_joints(joints);
    const double expected = 3.0 * kp / (kp + c);
    std::printf("  damping %.3e N m s/rad, gain %.3e: %.5f rad/s after 0.6 s (expected %.5f)\n", c,
                kp, joints[0].velocity, expected);
    EXPECT_NEAR(joints[0].velocity, expected, 1e-3 * expected);
  }
}

TEST(JointVelocity, RefusesAVelocityBeyondTheJointsLimit) {
  const std::string plugin =
      "<plugin filename=\"hydrolink\" name=\"hydrolink::JointVelocity\">"
      "<joint name=\"drive\"><velocity>-3</velocity></joint></plugin>";
  const scene::WorldConfig c = testing::load_text_world(
      held_world(HeldLink{}, "<limit><velocity>2</velocity></limit>", plugin), "velocity_limit");
  try {
    control::Controllers controllers(c);
    FAIL() << "accepted a velocity beyond the limit";
  } catch (const InputError &e) {
    const std::string what = e.what();
    std::cout << what << "\n";
    EXPECT_NE(what.find("velocity_limit.sdf:"), std::string::npos) << what;
    EXPECT_NE(what.find("<velocity>: -3 is beyond the velocity limit 2 of joint 'drive'"),
              std::string::npos)
        << what;
  }
}

// A slider held by the world follows a cubic path with the default gains. Critically damped PD
// with the path's rate fed forward lags by at most max |q*''| / omega^2 (its error is the
// acceleration filtered by a non-negative impulse response of area 1 / omega^2), and settles on
// the last waypoint.
TEST(JointTrajectory, FollowsItsPathWithinTheBoundOfCriticallyDampedPd) {
  HeldLink l;
  l.type = "prismatic";
  const std::string plugin =
      "      <plugin filename=\"hydrolink\" name=\"hydrolink::JointTrajectory\">\n"
      "        <joint name=\"drive\">\n"
      "          <waypoint>0.0 0.0</waypoint> <waypoint>0.3 0.03</waypoint>\n"
      "          <waypoint>0.5 0.04</waypoint> <waypoint>0.8 -0.02</waypoint>\n"
      "        </joint>\n"
      "      </plugin>\n";
  const control::Trajectory path({0.0, 0.3, 0.5, 0.8}, {0.0, 0.03, 0.04, -0.02},
                                 control::Interpolation::cubic);
  double acceleration = 0.0;
  for (double t = 0.0; t < 0.8; t += 1e-4)
    acceleration =
        std::max(acceleration, std::abs(path.velocity(t + 1e-4) - path.velocity(t)) / 1e-4);
  const double omega = control::default_bandwidth(0.001);
  const double bound = acceleration / (omega * omega);
  auto world = driver::build_world(testing::load_text_world(held_world(l, "", plugin), "path"));
  double worst = 0.0;
  std::vector<rigid::JointState> joints;
  testing::run_in_memory(*world, 1.2, [&](const driver::World &w, const sph::StepStats &) {
    w.rigid->read_joints(joints);
    worst = std::max(worst, std::abs(joints[0].position - path.position(w.fluid.time())));
  });
  std::printf(
      "  largest tracking error %.3f mm (bound %.3f mm: max |q''| %.3f m/s^2, omega %.1f "
      "rad/s); at 1.2 s %.2e m from the last waypoint\n",
      1e3 * worst, 1e3 * bound, acceleration, omega, joints[0].position + 0.02);
  EXPECT_LE(worst, 1.05 * bound);
  EXPECT_GT(worst, 0.2 * bound);  // the lag is real: the test would see a wrong gain
  EXPECT_NEAR(joints[0].position, -0.02, 1e-5);
}

const std::string kWave =
    "      <plugin filename=\"hydrolink\" name=\"hydrolink::TravellingWave\">\n"
    "        <amplitude>0.3</amplitude>\n"
    "        <kp>100</kp>\n"
    "      </plugin>\n";

TEST(Controllers, ReadsJointLimitsAndThePluginInsideTheModel) {
  const scene::WorldConfig c =
      testing::load_text_world(testing::chain_world(kWave), "control_chain");
  ASSERT_EQ(c.joints.size(), 2u);
  EXPECT_EQ(c.joints[0].dofs, 1);
  ASSERT_EQ(c.joints[0].axes.size(), 1u);
  EXPECT_EQ(c.joints[0].axes[0].lower, -0.5);
  EXPECT_EQ(c.joints[0].axes[0].upper, 0.6);
  EXPECT_EQ(c.joints[0].axes[0].effort, 0.05);
  EXPECT_EQ(c.joints[1].dofs, 0);
  ASSERT_EQ(c.controllers.size(), 1u);
  EXPECT_EQ(c.controllers[0].model, "chain");
  EXPECT_EQ(c.controllers[0].name, "hydrolink::TravellingWave");
}

TEST(Controllers, BoundEffortsByTheJointLimitAndLeaveOtherJointsAlone) {
  const scene::WorldConfig c =
      testing::load_text_world(testing::chain_world(kWave), "control_limit");
  control::Controllers controllers(c);
  ASSERT_FALSE(controllers.empty());
  const std::vector<control::JointState> state{{0.2, 0.0}, {0.0, 0.0}};
  std::vector<control::JointCommand> out(2);
  // After the default 1 s ramp the target is 0.3 sin(2 pi (t - 0)): kp = 100 asks for ~10 N m.
  controllers.command(1.25, state, out);
  EXPECT_NEAR(out[0].setpoint, 0.3, 1e-12);
  EXPECT_EQ(out[0].effort, 0.05);
  controllers.command(1.75, state, out);
  EXPECT_EQ(out[0].effort, -0.05);
  EXPECT_EQ(out[1].effort, 0.0);
  EXPECT_TRUE(std::isnan(out[1].setpoint));
}

void expect_refused(const std::string &plugin, const std::string &name,
                    const std::string &message) {
  const scene::WorldConfig c = testing::load_text_world(testing::chain_world(plugin), name);
  try {
    control::Controllers controllers(c);
    FAIL() << "accepted " << plugin;
  } catch (const InputError &e) {
    const std::string what = e.what();
    std::cout << what << "\n";
    EXPECT_NE(what.find(name + ".sdf:"), std::string::npos) << what;
    EXPECT_NE(what.find(message), std::string::npos) << what;
  }
}

TEST(Controllers, RefuseUnknownPluginsBadParametersAndTypos) {
  expect_refused("<plugin filename=\"hydrolink\" name=\"hydrolink::Wave\"/>", "control_unknown",
                 "unknown hydrolink plugin 'hydrolink::Wave'");
  expect_refused(
      "<plugin filename=\"hydrolink\" name=\"hydrolink::TravellingWave\">"
      "<frequency>-1</frequency></plugin>",
      "control_frequency", "<frequency>: must be positive");
  expect_refused(
      "<plugin filename=\"hydrolink\" name=\"hydrolink::TravellingWave\">"
      "<amplitud>0.2</amplitud></plugin>",
      "control_typo", "amplitude");
  expect_refused(std::string(kWave) + kWave, "control_twice", "already has a controller");
}

TEST(Controllers, RefuseJointsThatAreUnknownRepeatedOrMissingAndPathsOutOfOrderOrLimits) {
  const auto velocity = [](const std::string &joints) {
    return "<plugin filename=\"hydrolink\" name=\"hydrolink::JointVelocity\">" + joints +
           "</plugin>";
  };
  const auto trajectory = [](const std::string &waypoints) {
    return "<plugin filename=\"hydrolink\" name=\"hydrolink::JointTrajectory\"><joint "
           "name=\"yaw\">" +
           waypoints + "</joint></plugin>";
  };
  expect_refused(velocity("<joint name=\"pitch\"><velocity>1</velocity></joint>"),
                 "control_unknown_joint",
                 "no revolute, continuous or prismatic joint 'pitch' "
                 "(it has 'yaw')");
  expect_refused(velocity("<joint name=\"yaw\"><velocity>1</velocity></joint>"
                          "<joint name=\"yaw\"><velocity>2</velocity></joint>"),
                 "control_joint_twice", "joint 'yaw' is named twice");
  expect_refused(velocity(""), "control_no_joint", "<joint>: required");
  expect_refused(velocity("<joint name=\"yaw\"/>"), "control_no_velocity", "<velocity>: required");
  expect_refused(velocity("<joint name=\"yaw\"><velocity>1</velocity><kp>-2</kp></joint>"),
                 "control_negative_kp", "<kp>: must be positive");
  expect_refused(trajectory("<waypoint>0.5 0.1</waypoint><waypoint>0.5 0.2</waypoint>"),
                 "control_waypoint_order", "after the previous waypoint");
  expect_refused(trajectory("<waypoint>0.5 0.7</waypoint>"), "control_waypoint_limit",
                 "position 0.7 is outside the limits [-0.5, 0.6] of joint 'yaw'");
  expect_refused(trajectory("<waypoint>0.5</waypoint>"), "control_waypoint_short",
                 "\"time position\"");
  expect_refused(trajectory(""), "control_no_waypoint", "<waypoint>: required");
}

// joints.csv: one row per driven-capable joint per frame, the applied effort within the limit
// and the setpoint the wave's target at that time (set on the last rigid step before it).
TEST(Controllers, RunWritesJointsCsv) {
  auto world =
      driver::build_world(testing::load_text_world(testing::chain_world(kWave), "control_run"));
  driver::RunOptions options;
  options.end_time = 0.2;
  options.out = std::filesystem::temp_directory_path() /
                fmt::format("hydrolink_control_run_out_{}", static_cast<long>(::getpid()));
  driver::run(*world, options);
  std::ifstream in(options.out / "joints.csv");
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "time,model,joint,position,velocity,command,effort");
  int rows = 0;
  const control::TravellingWave reference(
      control::TravellingWaveParams{0.3, 1.0, 1.0, 0.0, 0.0, 1.0, {100, 0.02}}, 1);
  while (std::getline(in, line)) {
    ++rows;
    std::stringstream row(line);
    std::vector<std::string> f;
    for (std::string cell; std::getline(row, cell, ',');) f.push_back(cell);
    ASSERT_EQ(f.size(), 7u) << line;
    EXPECT_EQ(f[1], "chain");
    EXPECT_EQ(f[2], "yaw");  // the fixed joint has no row
    const double t = std::stod(f[0]);
    if (t > 0) {
      // Set on the last rigid step, at most 1 ms before t: the target moves < 2.2 rad/s.
      EXPECT_NEAR(std::stod(f[5]), reference.target(0, t), 2.5e-3) << line;
      EXPECT_LE(std::abs(std::stod(f[6])), 0.05) << line;
    }
  }
  EXPECT_EQ(rows, 1 + static_cast<int>(std::round(0.2 * world->config.output.rate)));
  std::filesystem::remove_all(options.out);
}

TEST(Controllers, OtherPluginsAreIgnoredWithAWarning) {
  const scene::WorldConfig c = testing::load_text_world(
      testing::chain_world("<plugin filename=\"gz-sim-joint-controller-system\" "
                           "name=\"gz::sim::systems::JointController\"/>"),
      "control_foreign");
  EXPECT_TRUE(c.controllers.empty());
  bool warned = false;
  for (const std::string &w : c.warnings)
    warned |= w.find("not a hydrolink plugin") != std::string::npos;
  EXPECT_TRUE(warned);
}

}  // namespace
}  // namespace hydrolink

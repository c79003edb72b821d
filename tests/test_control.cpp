// Joint control: the travelling wave's targets and PD efforts, the controllers' effort limits,
// and how the plugin element inside a model is read and refused.
#include "body_worlds.hpp"

#include "hydrolink/control/controllers.hpp"
#include "hydrolink/control/travelling_wave.hpp"
#include "hydrolink/input_error.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include <cmath>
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

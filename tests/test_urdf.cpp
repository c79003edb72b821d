// URDF models included from SDF (sdformat 12 converts them): tests/models/urdf_box is a box of
// 0.1 x 0.1 x 0.05 m and 0.25 kg with a 0.04 kg flap on a revolute hinge (limits +-0.8 rad).
// The scene must list both links with the URDF's masses and the joint, DART must build it, both
// links must get boundary particles, and a short run in the tank must keep the robot afloat and
// its hinge closed. Masses and shapes must come through exactly (1e-9); the run's bounds come
// from energy: released above its floating height, the base cannot bob further than an undamped
// oscillator would. A broken URDF is refused with urdfdom's reason in the message, and loading
// prints nothing of urdfdom's own (which sdformat also asks about every SDF file it fails on).
#include "body_worlds.hpp"

#include "hydrolink/input_error.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace hydrolink {
namespace {

using testing::TankSpec;

const TankSpec kTank;  // 0.2 x 0.2 m, 0.08 m of water, particle radius 5 mm
const std::string kModelDir = std::string(HYDROLINK_SOURCE_DIR) + "/tests/models/urdf_box";
const Eigen::Vector3d kBasePosition(0.1, 0.08, 0.105);  // bottom on the water surface
constexpr double kRun = 0.5;                            // s: one bob of the floating base

std::string include(const std::string &uri) {
  return fmt::format("    <include><uri>{}</uri><pose>{} {} {} 0 0 0</pose></include>\n", uri,
                     kBasePosition.x(), kBasePosition.y(), kBasePosition.z());
}

scene::WorldConfig load(const std::string &uri, const std::string &name) {
  return testing::load_text_world(testing::tank_world(kTank, include(uri)), name);
}

// Flap angle about the hinge (x axis of the base), from the two link frames.
double hinge_angle(const rigid::LinkState &base, const rigid::LinkState &flap) {
  const Eigen::Matrix3d r = base.pose.linear().transpose() * flap.pose.linear();
  return std::atan2(r(2, 1), r(1, 1));
}

void expect_urdf_box(const scene::WorldConfig &c) {
  ASSERT_EQ(c.links.size(), 2u);
  const scene::Link &base = c.links[0], &flap = c.links[1];
  EXPECT_EQ(base.model, "urdf_box");
  EXPECT_EQ(base.name, "base");
  EXPECT_EQ(flap.model, "urdf_box");
  EXPECT_EQ(flap.name, "flap");
  EXPECT_NEAR(base.mass, 0.25, 1e-9);
  EXPECT_NEAR(flap.mass, 0.04, 1e-9);
  EXPECT_LT((flap.center_of_mass - Eigen::Vector3d(0, 0.02, 0)).norm(), 1e-9);
  EXPECT_LT((base.pose.translation() - kBasePosition).norm(), 1e-9);
  // The flap's frame is the joint's origin, 0.05 m along y from the base.
  EXPECT_LT((flap.pose.translation() - kBasePosition - Eigen::Vector3d(0, 0.05, 0)).norm(), 1e-9);
  ASSERT_EQ(base.collisions.size(), 1u);
  ASSERT_EQ(flap.collisions.size(), 1u);
  const auto *hull = std::get_if<scene::Box>(&base.collisions[0].shape);
  const auto *blade = std::get_if<scene::Box>(&flap.collisions[0].shape);
  ASSERT_TRUE(hull && blade);
  EXPECT_LT((hull->size - Eigen::Vector3d(0.1, 0.1, 0.05)).norm(), 1e-9);
  EXPECT_LT((blade->size - Eigen::Vector3d(0.1, 0.04, 0.02)).norm(), 1e-9);
  ASSERT_EQ(c.joints.size(), 1u);
  EXPECT_EQ(c.joints[0].model, "urdf_box");
  EXPECT_EQ(c.joints[0].name, "hinge");
  EXPECT_EQ(c.joints[0].type, "revolute");
  EXPECT_EQ(c.joints[0].parent, "base");
  EXPECT_EQ(c.joints[0].child, "flap");
}

// Through the model directory (model.config names model.urdf), the usual Gazebo layout.
TEST(Urdf, ModelDirectoryLoadsWithMassesAndJoint) {
  const scene::WorldConfig c = load(kModelDir, "urdf_dir");
  expect_urdf_box(c);
  std::printf("  %zu links (base %.3f kg, flap %.3f kg), joint %s: %s, %s -> %s\n", c.links.size(),
              c.links.at(0).mass, c.links.at(1).mass, c.joints.at(0).name.c_str(),
              c.joints.at(0).type.c_str(), c.joints.at(0).parent.c_str(),
              c.joints.at(0).child.c_str());
}

// sdformat 12.3 also converts a .urdf file named directly by the <uri>.
TEST(Urdf, UrdfFileIncludedDirectly) {
  expect_urdf_box(load(kModelDir + "/model.urdf", "urdf_file"));
}

TEST(Urdf, BuildsAndStaysAfloat) {
  auto world = driver::build_world(load(kModelDir, "urdf_run"));
  ASSERT_TRUE(world->rigid);
  const auto &links = world->boundary.links();
  ASSERT_EQ(links.link_count(), 2u);
  std::printf("  boundary particles: base %zu, flap %zu; fluid particles %zu\n", links.count_of(0),
              links.count_of(1), world->fluid.particles().size());
  EXPECT_GT(links.count_of(0), 100u);
  EXPECT_GT(links.count_of(1), 20u);

  // Both links are 500 kg/m^3, so at rest the base floats half immersed: its centre on the
  // free surface, which the 0.29 kg of the robot raise by 0.29e-3 m^3 / side^2.
  const double level = (testing::fluid_volume(*world) + 0.29 / 1000.0) / (kTank.side * kTank.side);
  const double release = kBasePosition.z();
  bool finite = true;
  double lowest = 1e9, rebound = -1e9, worst_angle = 0.0, worst_gap = 0.0;
  testing::run_in_memory(*world, kRun, [&](const driver::World &w, const sph::StepStats &) {
    const rigid::LinkState base = testing::link_state(w, 0), flap = testing::link_state(w, 1);
    for (const rigid::LinkState &s : {base, flap})
      finite = finite && s.pose.matrix().allFinite() && s.linear_velocity.allFinite() &&
               s.angular_velocity.allFinite();
    if (!finite) return;
    lowest = std::min(lowest, base.center_of_mass.z());
    if (w.fluid.time() > 0.25) rebound = std::max(rebound, base.center_of_mass.z());
    worst_angle = std::max(worst_angle, std::abs(hinge_angle(base, flap)));
    // The hinge point, seen from both links.
    const Eigen::Vector3d hinge = base.pose * Eigen::Vector3d(0, 0.05, 0);
    worst_gap = std::max(worst_gap, (flap.pose.translation() - hinge).norm());
  });
  std::printf(
      "  %.2f s: base centre released at %.1f mm, lowest %.1f, rebound to %.1f "
      "(rest: %.1f, the free surface); |flap angle| <= %.3f rad, hinge gap <= %.4f mm\n",
      world->fluid.time(), 1e3 * release, 1e3 * lowest, 1e3 * rebound, 1e3 * level, worst_angle,
      1e3 * worst_gap);
  ASSERT_TRUE(finite);
  EXPECT_GE(world->fluid.time(), kRun - 1e-9);
  // Released from rest about 18 mm above its rest height, the base bobs: undamped, it would
  // dip as far below (energy), so it stays above 2 level - release; it dips below the rest
  // height and rebounds lower than where it started.
  EXPECT_GT(lowest, 2.0 * level - release);
  EXPECT_LT(lowest, level);
  EXPECT_LT(rebound, release);
  EXPECT_GT(rebound, lowest + 0.005);
  EXPECT_LT(worst_angle, 0.8 + 0.05);  // the URDF's limits, and DART's limit slack
  EXPECT_LT(worst_gap, 1e-4);          // DART keeps the joint closed
}

// Loads `text` as NAME, expecting an InputError: returns its message, and in `printed` what
// the load wrote to stderr.
std::string load_error(const std::string &text, const std::string &name, std::string &printed) {
  std::string message = "no InputError";
  ::testing::internal::CaptureStderr();
  try {
    testing::load_text_world(text, name);
  } catch (const InputError &e) {
    message = e.what();
  }
  printed = ::testing::internal::GetCapturedStderr();
  std::printf("  error: %s\n  printed: '%s'\n", message.c_str(), printed.c_str());
  return message;
}

TEST(Urdf, ABrokenUrdfIsRefusedWithUrdfdomsReasonAndNothingPrinted) {
  std::stringstream urdf;
  urdf << std::ifstream(kModelDir + "/model.urdf").rdbuf();
  std::string broken = urdf.str();
  const std::string child = "<child link=\"flap\"/>";
  ASSERT_NE(broken.find(child), std::string::npos);
  broken.replace(broken.find(child), child.size(), "<child link=\"nothing\"/>");
  const auto file = std::filesystem::temp_directory_path() /
                    fmt::format("hydrolink_broken_{}.urdf", static_cast<long>(::getpid()));
  std::ofstream(file) << broken;
  std::string printed;
  const std::string message =
      load_error(testing::tank_world(kTank, include(file.string())), "urdf_broken", printed);
  EXPECT_NE(message.find("urdfdom: Failed to build tree: child link [nothing]"), std::string::npos);
  EXPECT_EQ(printed, "");
}

TEST(Urdf, AnSdfErrorPrintsNothingOfUrdfdom) {
  std::string world = testing::tank_world(kTank, "");
  const std::string gravity = "<gravity>0 0 -9.81</gravity>";
  world.replace(world.find(gravity), gravity.size(), "<gravity>nan 0 -9.81</gravity>");
  std::string printed;
  const std::string message = load_error(world, "nan_gravity", printed);
  EXPECT_NE(message.find("<gravity>"), std::string::npos);
  EXPECT_EQ(printed, "");
}

}  // namespace
}  // namespace hydrolink

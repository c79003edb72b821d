// The rigid engine's saved state: a freshly built world given restore_state(save_state())
// steps on bit for bit as the world it was saved from, through contacts (bodies falling on the
// tank floor), joint limits and joint efforts; a state of another world is refused.
#include "body_worlds.hpp"

#include "hydrolink/rigid/factory.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <stdexcept>

namespace hydrolink {
namespace {

// Steps `world` from step `from` to `to` with inputs that depend on the step number only, and
// returns every link state read after each step, as raw bytes.
std::vector<rigid::LinkState> drive(rigid::RigidWorld &world, std::size_t links, std::size_t joints,
                                    int from, int to) {
  std::vector<rigid::LinkState> seen, now;
  for (int k = from; k < to; ++k) {
    std::vector<rigid::Wrench> wrenches(links);
    for (std::size_t l = 0; l < links; ++l)
      wrenches[l] = {Vec3(0.02 * std::sin(0.1 * k + l), 0.0, 0.01 * std::cos(0.07 * k)),
                     Vec3(0.0, 0.0, 1e-4 * std::sin(0.05 * k))};
    std::vector<double> efforts(joints, 0.04 * std::sin(0.2 * k));
    world.step(world.max_step(), wrenches, efforts);
    world.read_links(now);
    seen.insert(seen.end(), now.begin(), now.end());
  }
  return seen;
}

bool same_bits(const rigid::LinkState &a, const rigid::LinkState &b) {
  const auto bytes_equal = [](const auto &x, const auto &y) {
    return std::memcmp(x.data(), y.data(), sizeof(double) * x.size()) == 0;
  };
  return bytes_equal(a.pose.matrix(), b.pose.matrix()) &&
         bytes_equal(a.linear_velocity, b.linear_velocity) &&
         bytes_equal(a.angular_velocity, b.angular_velocity);
}

void expect_restored_world_steps_identically(const scene::WorldConfig &config) {
  constexpr int kSaveAt = 300, kEnd = 600;
  const std::size_t links = config.links.size(), joints = config.joints.size();
  auto whole = rigid::make_rigid_world(config);
  ASSERT_TRUE(whole);
  drive(*whole, links, joints, 0, kSaveAt);
  const std::vector<double> state = whole->save_state();
  const double saved_at = whole->time();
  const std::vector<rigid::LinkState> expected = drive(*whole, links, joints, kSaveAt, kEnd);

  auto restored = rigid::make_rigid_world(config);
  restored->restore_state(state);
  EXPECT_EQ(restored->time(), saved_at);
  const std::vector<rigid::LinkState> got = drive(*restored, links, joints, kSaveAt, kEnd);
  ASSERT_EQ(got.size(), expected.size());
  std::size_t differing = 0;
  for (std::size_t k = 0; k < got.size(); ++k) differing += !same_bits(got[k], expected[k]);
  std::printf(
      "  %zu numbers of state, %zu link states compared, %zu differ; link 0 at z = %.4f m "
      "when saved, %.4f m at the end\n",
      state.size(), got.size(), differing, expected.front().pose.translation().z(),
      expected.back().pose.translation().z());
  EXPECT_EQ(differing, 0u);
}

TEST(RigidState, FloatingBoxFallingOnTheFloor) {
  expect_restored_world_steps_identically(
      scene::load_world(std::string(HYDROLINK_SOURCE_DIR) + "/worlds/floating_box.sdf"));
}

TEST(RigidState, ChainWithJointLimitsAndEfforts) {
  expect_restored_world_steps_identically(
      testing::load_text_world(testing::chain_world(""), "rigid_state_chain"));
}

TEST(RigidState, Amphibot) {
  expect_restored_world_steps_identically(
      scene::load_world(std::string(HYDROLINK_SOURCE_DIR) + "/worlds/amphibot_forward.sdf"));
}

TEST(RigidState, RefusesTheStateOfAnotherWorld) {
  auto box = rigid::make_rigid_world(
      scene::load_world(std::string(HYDROLINK_SOURCE_DIR) + "/worlds/floating_box.sdf"));
  auto chain = rigid::make_rigid_world(
      testing::load_text_world(testing::chain_world(""), "rigid_state_other"));
  EXPECT_THROW(chain->restore_state(box->save_state()), std::invalid_argument);
}

}  // namespace
}  // namespace hydrolink

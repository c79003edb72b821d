// worlds/soft_grasp.sdf: two fingers on prismatic joints squeeze a soft ball and a third joint
// lifts them. Friction holds the ball against its weight m g only while the fingers squeeze with
// more than m g / (2 mu) each (Coulomb). The fingers' effort limit sets that squeeze: their
// servos aim 5 mm into the ball and push at the limit. At 1.5 times the threshold the ball
// rises with the palm, slipping less than 2 mm (the creep speed, 1 mm/s, over the 0.5 s lift is
// 0.5 mm); at 0.75 times it stays behind, rising less than a fifth of the palm's travel.
#include "body_worlds.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <iterator>

namespace hydrolink {
namespace {

constexpr double kMu = 0.8, kG = 9.81;

std::string grasp_world(double finger_effort) {
  std::ifstream in(std::string(HYDROLINK_SOURCE_DIR) + "/worlds/soft_grasp.sdf");
  std::string text{std::istreambuf_iterator<char>(in), {}};
  // The fingers' limits (the lift's is 50 N).
  const std::string limit = "<effort>5</effort>";
  const std::string mine = fmt::format("<effort>{}</effort>", finger_effort);
  int replaced = 0;
  for (auto at = text.find(limit); at != std::string::npos;
       at = text.find(limit, at + mine.size()), ++replaced)
    text.replace(at, limit.size(), mine);
  EXPECT_EQ(replaced, 2);
  EXPECT_NE(text.find(fmt::format("<friction>{}</friction>", kMu)), std::string::npos);
  return text;
}

double ball_height(const sph::ElasticSolids &s) {
  double z = 0.0, mass = 0.0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    z += s.mass(i) * s.x()[i].z();
    mass += s.mass(i);
  }
  return z / mass;
}

double ball_mass(const sph::ElasticSolids &s) {
  double mass = 0.0;
  for (std::size_t i = 0; i < s.size(); ++i) mass += s.mass(i);
  return mass;
}

TEST(SoftGrasp, FrictionHoldsTheBallAboveCoulombsSqueezeAndNotBelow) {
  // The threshold, from the ball's mass as the world fills it.
  const double threshold = [] {
    auto world = driver::build_world(testing::load_text_world(grasp_world(5.0), "soft_grasp"));
    return ball_mass(world->solids) * kG / (2.0 * kMu);
  }();
  for (const double share : {1.5, 0.75}) {
    auto world = driver::build_world(
        testing::load_text_world(grasp_world(share * threshold), "soft_grasp_limited"));
    const double ball0 = ball_height(world->solids);
    const double palm0 = testing::link_state(*world, 0).center_of_mass.z();
    testing::run_in_memory(*world, 1.1, [](const driver::World &, const sph::StepStats &) {});
    const double ball = ball_height(world->solids) - ball0;
    const double palm = testing::link_state(*world, 0).center_of_mass.z() - palm0;
    std::printf(
        "  fingers at %.2f N, %.2f times m g / (2 mu) = %.3f N: palm up %.2f mm, ball %.2f mm\n",
        share * threshold, share, threshold, 1e3 * palm, 1e3 * ball);
    ASSERT_GT(palm, 0.03);
    if (share > 1.0) {
      EXPECT_NEAR(ball, palm, 0.002);
    } else {
      EXPECT_LT(ball, 0.2 * palm);
    }
  }
}

}  // namespace
}  // namespace hydrolink

// driver::Session, the Python API's core, tested here so that it also runs under the
// sanitizers: save/restore and reset reproduce a run bit for bit on a world that has stepped,
// steps land on the output frame times, and joint overrides replace the controller's efforts
// for one step. tests/python checks the binding over it.
#include "hydrolink/driver/session.hpp"
#include "hydrolink/input_error.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <string>

namespace hydrolink {
namespace {

const std::string kStirred = std::string(HYDROLINK_SOURCE_DIR) + "/tests/worlds/stirred_tank.sdf";

// The particle state, in id order, as bytes.
std::string particle_bytes(const driver::Session &s) {
  const sph::FluidParticles &p = s.world().fluid.particles();
  std::string out;
  for (std::uint32_t i : p.id_order()) {
    out.append(reinterpret_cast<const char *>(p.x[i].data()), sizeof(Vec3f));
    out.append(reinterpret_cast<const char *>(p.v[i].data()), sizeof(Vec3f));
    out.append(reinterpret_cast<const char *>(&p.pressure[i]), sizeof(float));
  }
  return out;
}

void steps(driver::Session &s, int n) {
  for (int k = 0; k < n; ++k) s.step();
}

TEST(Session, RestoreAndResetRepeatTheRunBitForBit) {
  driver::Session s(kStirred);
  const std::string start = particle_bytes(s);
  steps(s, 8);
  const std::string saved = s.save();
  const double saved_time = s.world().fluid.time();
  steps(s, 8);
  const std::string continued = particle_bytes(s);
  const double joint = s.world().exchange.joints.at(0).position;
  s.restore(saved);
  EXPECT_EQ(s.world().fluid.time(), saved_time);
  steps(s, 8);
  EXPECT_EQ(particle_bytes(s), continued);
  EXPECT_EQ(s.world().exchange.joints.at(0).position, joint);
  s.reset();
  EXPECT_EQ(s.world().fluid.time(), 0.0);
  EXPECT_EQ(particle_bytes(s), start);
  EXPECT_THROW(s.restore(saved.substr(0, saved.size() / 2)), InputError);
}

TEST(Session, AdvanceLandsOnTheFrameTimes) {
  driver::Session s(kStirred);
  const double rate = s.world().config.output.rate;
  for (int k = 1; k <= 3; ++k) {
    s.advance(1.0 / rate);
    EXPECT_NEAR(s.world().fluid.time(), k / rate, 1e-9 * k);
  }
  // step() never passes the next frame time, nor max_dt.
  s.step(1e-4);
  EXPECT_NEAR(s.world().fluid.time(), 3 / rate + 1e-4, 1e-9);  // the step is a float
  while (s.world().fluid.time() < 4 / rate - 1e-9) s.step();
  EXPECT_NEAR(s.world().fluid.time(), 4 / rate, 1e-9);
  EXPECT_THROW(s.advance(-1.0), std::invalid_argument);
  EXPECT_THROW(s.step(0.0), std::invalid_argument);
}

TEST(Session, JointOverridesReplaceTheControllerForOneStep) {
  driver::Session s(kStirred);
  steps(s, 10);
  ASSERT_GT(s.world().exchange.efforts.at(0), 0.0);  // the JointVelocity controller's
  s.controllers().set_override(0, {control::JointOverride::Kind::kEffort, -0.25});
  s.step();
  EXPECT_EQ(s.world().exchange.efforts.at(0), -0.25);
  // A target with given gains: the last rigid sub-step's effort is the PD law's.
  const control::PdGains gains{0.5, 0.01};
  s.controllers().set_override(0, {control::JointOverride::Kind::kTarget, 1.0, 0.5, gains});
  s.step();
  const rigid::JointState j = s.world().exchange.joints.at(0);
  EXPECT_DOUBLE_EQ(s.world().exchange.efforts.at(0), gains.effort(1.0, 0.5, j));
  EXPECT_EQ(s.world().exchange.commands.at(0).setpoint, 1.0);
  s.step();  // the controller again, aiming at its velocity
  const double setpoint = s.world().exchange.commands.at(0).setpoint;
  EXPECT_GT(setpoint, 0.0);
  EXPECT_LE(setpoint, 2.0);
}

}  // namespace
}  // namespace hydrolink

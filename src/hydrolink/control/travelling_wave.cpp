#include "hydrolink/control/travelling_wave.hpp"

#include <cmath>
#include <numbers>

namespace hydrolink::control {

TravellingWave::TravellingWave(const TravellingWaveParams &params, int joints)
    : p_(params), ramp_{params.start_time, params.ramp_time}, joints_(joints) {}

double TravellingWave::phase(int i, double t) const {
  constexpr double two_pi = 2.0 * std::numbers::pi;
  return two_pi * p_.frequency * (t - p_.start_time) - two_pi * p_.wave_number * i / joints_;
}

double TravellingWave::target(int i, double t) const {
  return ramp_.value(t) * (p_.amplitude * std::sin(phase(i, t)) + p_.bias);
}

double TravellingWave::target_rate(int i, double t) const {
  const double omega = 2.0 * std::numbers::pi * p_.frequency;
  return ramp_.rate(t) * (p_.amplitude * std::sin(phase(i, t)) + p_.bias) +
         ramp_.value(t) * p_.amplitude * omega * std::cos(phase(i, t));
}

void TravellingWave::command(double time, std::span<const JointState> joints,
                             std::span<JointCommand> out) {
  for (int i = 0; i < joints_; ++i) {
    const double target_angle = target(i, time);
    out[i] = {p_.gains.effort(target_angle, target_rate(i, time), joints[i]), target_angle};
  }
}

std::unique_ptr<Controller> make_travelling_wave(const scene::PluginElement &element,
                                                 const ModelJoints &model) {
  element.expect_children(
      {"amplitude", "frequency", "wave_number", "bias", "start_time", "ramp_time", "kp", "kd"});
  TravellingWaveParams p;
  const auto read = [&](const char *name, double &value, const Range &range) {
    if (const auto e = element.child(name)) value = e->to_double(range);
  };
  const Range any{-kInf, kInf, false, false};
  read("amplitude", p.amplitude, kNonNegative);
  read("frequency", p.frequency, kPositive);
  read("wave_number", p.wave_number, any);
  read("bias", p.bias, any);
  read("start_time", p.start_time, kNonNegative);
  read("ramp_time", p.ramp_time, kNonNegative);
  read("kp", p.gains.kp, kPositive);
  read("kd", p.gains.kd, kNonNegative);
  if (model.joints.empty())
    element.fail("the model has no revolute, continuous or prismatic joint to drive");
  return std::make_unique<TravellingWave>(p, static_cast<int>(model.joints.size()));
}

}  // namespace hydrolink::control

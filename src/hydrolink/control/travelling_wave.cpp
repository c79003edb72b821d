#include "hydrolink/control/travelling_wave.hpp"

#include <cmath>
#include <numbers>

namespace hydrolink::control {

TravellingWave::TravellingWave(const TravellingWaveParams &params, int joints)
    : p_(params), joints_(joints) {}

double TravellingWave::ramp(double t) const {
  if (t <= p_.start_time) return 0.0;
  if (p_.ramp_time <= 0.0) return 1.0;
  return std::min(1.0, (t - p_.start_time) / p_.ramp_time);
}

double TravellingWave::ramp_rate(double t) const {
  const bool ramping = p_.ramp_time > 0.0 && t > p_.start_time && t < p_.start_time + p_.ramp_time;
  return ramping ? 1.0 / p_.ramp_time : 0.0;
}

double TravellingWave::phase(int i, double t) const {
  constexpr double two_pi = 2.0 * std::numbers::pi;
  return two_pi * p_.frequency * (t - p_.start_time) - two_pi * p_.wave_number * i / joints_;
}

double TravellingWave::target(int i, double t) const {
  return ramp(t) * (p_.amplitude * std::sin(phase(i, t)) + p_.bias);
}

double TravellingWave::target_rate(int i, double t) const {
  const double omega = 2.0 * std::numbers::pi * p_.frequency;
  return ramp_rate(t) * (p_.amplitude * std::sin(phase(i, t)) + p_.bias) +
         ramp(t) * p_.amplitude * omega * std::cos(phase(i, t));
}

void TravellingWave::command(double time, std::span<const JointState> joints,
                             std::span<JointCommand> out) {
  for (int i = 0; i < joints_; ++i) {
    const double target_angle = target(i, time);
    out[i] = {p_.gains.effort(target_angle, target_rate(i, time), joints[i]), target_angle};
  }
}

std::unique_ptr<Controller> make_travelling_wave(const scene::PluginElement &element, int joints) {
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
  if (joints == 0)
    element.fail("the model has no revolute, continuous or prismatic joint to drive");
  return std::make_unique<TravellingWave>(p, joints);
}

}  // namespace hydrolink::control

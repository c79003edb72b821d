// A travelling wave of joint angles, the classic open-loop gait of anguilliform (eel, lamprey)
// swimmers and snake robots (Crespi & Ijspeert 2008, "Online optimization of swimming and
// crawling in an amphibious snake robot", IEEE Trans. Robotics 24(1), eq. 1 without the CPG):
//   target_i(t) = s(t) * (A sin(2 pi f (t - t0) - 2 pi k i / N) + bias),
// i = 0 at the head, N joints, k body waves along the body (k < 0 sends the wave to the head),
// s(t) a ramp from 0 at t0 = <start_time> to 1 at t0 + <ramp_time>. Joints track the target with
// PD gains on angle and rate.
#pragma once

#include "hydrolink/control/controller.hpp"
#include "hydrolink/scene/sdf_element.hpp"

#include <memory>

namespace hydrolink::control {

struct TravellingWaveParams {
  double amplitude = 0.4;    // rad, <amplitude>
  double frequency = 1.0;    // Hz, <frequency>
  double wave_number = 1.0;  // body waves along the body, <wave_number>
  double bias = 0.0;         // rad, added to every joint, <bias>
  double start_time = 0.0;   // s, <start_time>
  double ramp_time = 1.0;    // s, <ramp_time>
  PdGains gains{2.0, 0.02};  // <kp> N m/rad, <kd> N m s/rad
};

class TravellingWave final : public Controller {
 public:
  TravellingWave(const TravellingWaveParams &params, int joints);
  void command(double time, std::span<const JointState> joints,
               std::span<JointCommand> out) override;

  // Target angle of joint i and its rate at time t.
  double target(int i, double t) const;
  double target_rate(int i, double t) const;

 private:
  double phase(int i, double t) const;

  TravellingWaveParams p_;
  Ramp ramp_;
  int joints_;
};

// Reads the <plugin name="hydrolink::TravellingWave"> element; it drives all of `model`'s joints.
std::unique_ptr<Controller> make_travelling_wave(const scene::PluginElement &element,
                                                 const ModelJoints &model);

}  // namespace hydrolink::control

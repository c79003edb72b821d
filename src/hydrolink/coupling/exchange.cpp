#include "hydrolink/coupling/exchange.hpp"

#include <chrono>
#include <cmath>

namespace hydrolink::coupling {

namespace {

using Clock = std::chrono::steady_clock;

double seconds(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration<double>(b - a).count();
}

}  // namespace

void advance_rigid(const RigidSide &side, double dt, Exchange &state) {
  const auto start = Clock::now();
  rigid::RigidWorld &rigid = *side.rigid;
  const int steps = std::max(1, static_cast<int>(std::ceil(dt / rigid.max_step() - 1e-9)));
  const double h = dt / steps;
  for (int s = 0; s < steps; ++s) {
    if (side.controllers && !side.controllers->empty()) {
      rigid.read_joints(state.joints);
      state.commands.resize(state.joints.size());
      side.controllers->command(rigid.time(), state.joints, state.commands);
      state.efforts.resize(state.commands.size());
      for (std::size_t j = 0; j < state.commands.size(); ++j)
        state.efforts[j] = state.commands[j].effort;
    }
    rigid.step(h, state.wrenches, state.efforts);
  }
  state.rigid_seconds += seconds(start, Clock::now());
}

std::vector<rigid::Wrench> joint_wrenches(const std::vector<scene::Link> &links,
                                          const Vec3 &gravity, double dt, const Exchange &state,
                                          const std::vector<rigid::LinkState> &after) {
  std::vector<rigid::Wrench> out(links.size());
  const auto angular_momentum = [&](std::size_t l, const rigid::LinkState &s) {
    const Eigen::Matrix3d axes = s.pose.linear();
    return Vec3(axes * links[l].inertia * axes.transpose() * s.angular_velocity);
  };
  for (std::size_t l = 0; l < links.size(); ++l) {
    const rigid::LinkState &a = state.links[l], &b = after[l];
    out[l].force = links[l].mass * (b.linear_velocity - a.linear_velocity) / dt -
                   links[l].mass * gravity - state.wrenches[l].force;
    out[l].torque =
        (angular_momentum(l, b) - angular_momentum(l, a)) / dt - state.wrenches[l].torque;
  }
  return out;
}

rigid::Wrench wrench_of(const sph::BoundaryImpulse &impulse, const Vec3 &center_of_mass,
                        double dt) {
  // The angular impulse is about the world origin; about c it is L - c x J.
  return {impulse.linear / dt, (impulse.angular - center_of_mass.cross(impulse.linear)) / dt};
}

const sph::StepStats &step_fluid(sph::Simulation &fluid, EmittersAndSinks &flow,
                                 boundary::BoundarySet &boundary, const RigidSide &side,
                                 Exchange &state, double max_dt, sph::TimeStepBound limit) {
  const auto start = Clock::now();
  if (side.rigid) side.rigid->read_links(state.links);
  const auto flow_start = Clock::now();
  flow.apply(fluid, state.links);
  const auto flow_end = Clock::now();
  boundary.update(state.links, fluid.particles().x, flow.escape_floor());
  const auto fluid_start = Clock::now();
  const sph::StepStats &stats = fluid.step(boundary.view(), max_dt, limit);
  const auto fluid_end = Clock::now();
  const std::vector<sph::BoundaryImpulse> &impulses = fluid.boundary_impulses();
  const std::vector<sph::BoundaryImpulse> &thrust = flow.reactions();
  state.wrenches.resize(state.links.size());
  for (std::size_t k = 0; k < state.links.size(); ++k) {
    sph::BoundaryImpulse j = impulses[k + 1];
    if (k < thrust.size()) {
      j.linear += thrust[k].linear;
      j.angular += thrust[k].angular;
    }
    state.wrenches[k] = wrench_of(j, state.links[k].center_of_mass, stats.dt);
  }
  state.boundary_seconds += seconds(start, flow_start) + seconds(flow_end, fluid_start);
  state.flow_seconds += seconds(flow_start, flow_end);
  state.rigid_seconds += seconds(fluid_end, Clock::now());
  return stats;
}

}  // namespace hydrolink::coupling

// The fluid's inflow and outflow, applied at the start of each exchange: the sinks take the
// particles inside them and the escape floor those that fell out of the world, and each emitter
// drives the layers still in its nozzle and adds the layers due by now (sph/emitter.hpp), from
// where its link is and moving with it. What it carries from one exchange to the next (layers
// out and driven, particles emitted, removed and escaped) goes into checkpoints.
//
// An emitter on a link pushes back on it (a jet's thrust): the link receives minus the momentum
// its emitter gave the fluid, the new particles' m v and the driving of the layers in the
// nozzle, m (v - v_before), as if the fluid came from a supply at rest in the world. So the
// momentum of fluid and bodies together stays what gravity and the static walls make it.
#pragma once

#include "hydrolink/rigid/link_state.hpp"
#include "hydrolink/sph/boundary_impulse.hpp"
#include "hydrolink/sph/emitter.hpp"
#include "hydrolink/sph/simulation.hpp"
#include "hydrolink/sph/sink.hpp"

#include <cstdint>
#include <limits>
#include <optional>
#include <span>
#include <vector>

namespace hydrolink::coupling {

class EmittersAndSinks {
 public:
  struct Emitter {
    sph::EmitterModel model;
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();  // in its link's frame, or the world's
    int link = -1;                                           // -1: the world
  };
  // A layer still driven: its particles have ids first_id .. first_id + the emitter's points - 1.
  // All fields 64-bit, so that checkpoints hold no padding.
  struct DrivenLayer {
    std::uint64_t emitter, layer;
    std::int64_t first_id;
  };
  struct State {
    std::vector<std::uint64_t> layers;  // out so far, per emitter
    std::vector<DrivenLayer> driven;
    std::uint64_t emitted = 0, removed = 0;
    // Layers not emitted because the fluid held max_particles already.
    std::uint64_t dropped_layers = 0;
    // Of `removed`, those below the escape floor; when and where the first one was.
    std::uint64_t escaped = 0;
    double first_escape_time = std::numeric_limits<double>::quiet_NaN();
    Vec3 first_escape = Vec3::Zero();
  };

  EmittersAndSinks() = default;
  EmittersAndSinks(std::vector<Emitter> emitters, std::vector<sph::SinkModel> sinks,
                   std::optional<sph::EscapeFloor> floor, std::size_t max_particles);

  // At fluid.time(), with the links as they stand at the start of the exchange.
  void apply(sph::Simulation &fluid, std::span<const rigid::LinkState> links);

  bool empty() const { return emitters_.empty() && sinks_.empty() && !floor_; }
  const std::vector<Emitter> &emitters() const { return emitters_; }
  const std::optional<sph::EscapeFloor> &escape_floor() const { return floor_; }
  const State &state() const { return state_; }
  // Throws std::invalid_argument for a state of another number of emitters.
  void restore(State state);
  // Energy the last apply() brought in, J: the kinetic energy of the new particles and the work
  // of driving the layers in the nozzles (the divergence watch counts it as supplied).
  double emitted_energy() const { return emitted_energy_; }
  // What the last apply() changed the fluid's mechanical energy (sph::mechanical_energy) by, J:
  // the particles it added and moved along their nozzles, less those it removed.
  double flow_energy() const { return flow_energy_; }
  // The impulse the last apply() gave each link through its emitters (one entry per link).
  const std::vector<sph::BoundaryImpulse> &reactions() const { return reactions_; }

 private:
  // Removes the particles in a sink or below the floor, counting them in state_.
  void remove_outflow(sph::Simulation &fluid);
  // Puts the driven layers back on their paths; returns the work that took, J.
  double drive(sph::Simulation &fluid, double time, std::span<const sph::EmitterMotion> motions);
  sph::EmitterMotion motion_of(const Emitter &e, std::span<const rigid::LinkState> links) const;
  // Books on the emitter's link the reaction to giving mass m the velocity change dv at x.
  void push_back_on_link(std::size_t emitter, const Vec3 &x, double m, const Vec3 &dv);

  std::vector<Emitter> emitters_;
  std::vector<sph::SinkModel> sinks_;
  std::optional<sph::EscapeFloor> floor_;
  std::size_t max_particles_ = 0;
  State state_;
  double emitted_energy_ = 0.0, flow_energy_ = 0.0;
  std::vector<sph::BoundaryImpulse> reactions_;
};

}  // namespace hydrolink::coupling

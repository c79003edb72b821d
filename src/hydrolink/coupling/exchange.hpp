// One exchange between the fluid and the rigid world, as the coupling contract of
// ../shared/ARCHITECTURE.md lays it out, in two halves (as MuJoCo's mj_step1 and mj_step2) so
// that the solids can step between them and add their share to the wrenches:
//   step_fluid:    read link states -> emitters and sinks -> place boundaries -> fluid step ->
//                  link wrenches
//   advance_rigid: rigid sub-steps, each: read joints -> control -> rigid step
#pragma once

#include "hydrolink/boundary/boundary_set.hpp"
#include "hydrolink/control/controllers.hpp"
#include "hydrolink/coupling/emitters_and_sinks.hpp"
#include "hydrolink/rigid/rigid_world.hpp"
#include "hydrolink/sph/simulation.hpp"

#include <vector>

namespace hydrolink::coupling {

// The exchange: what crossed between the two sides in the last coupled step.
struct Exchange {
  std::vector<rigid::LinkState> links;  // at the start of the exchange
  std::vector<rigid::Wrench> wrenches;  // the fluid's and the carried solids', over the exchange
  // What the joints and the controllers put on each link over the exchange, as
  // joint_wrenches() measures it; only kept for worlds with solids (empty otherwise).
  std::vector<rigid::Wrench> joint_wrenches;
  // Joint states and commands of the last rigid sub-step, one per scene joint.
  std::vector<rigid::JointState> joints;
  std::vector<control::JointCommand> commands;
  std::vector<double> efforts;
  // Wall-clock seconds spent outside the fluid step, over all exchanges: reading link states
  // and placing their boundary particles; emitters and sinks; wrenches, control and rigid
  // sub-steps.
  double boundary_seconds = 0.0, flow_seconds = 0.0, rigid_seconds = 0.0;
  double coupling_seconds() const { return boundary_seconds + flow_seconds + rigid_seconds; }
};

// The moving side of a world; rigid is null when no model moves.
struct RigidSide {
  rigid::RigidWorld *rigid = nullptr;
  control::Controllers *controllers = nullptr;
};

// The fluid half of an exchange, no longer than max_dt (a limit of kind `limit`, see
// sph::Simulation::step): the link states at its start into state.links, and the wrenches the
// fluid (and the emitters' thrust) put on them into state.wrenches. Throws
// sph::DivergenceError.
const sph::StepStats &step_fluid(sph::Simulation &fluid, EmittersAndSinks &flow,
                                 boundary::BoundarySet &boundary, const RigidSide &side,
                                 Exchange &state, double max_dt, sph::TimeStepBound limit);

// The rigid half of an exchange: dt in equal steps no longer than the rigid world's own, each
// re-applying state.wrenches and the controllers' fresh efforts.
void advance_rigid(const RigidSide &side, double dt, Exchange &state);

// What the joints and the controllers put on each link (one per link, `links` as the rigid
// engine has them) over the exchange of dt that took it from state.links to `after`: its
// momentum's change less its weight's impulse and state.wrenches'. The solids' step takes it
// as part of what else acts on a link over the next step (boundary/solid_contact.hpp), a lagged
// estimate of its joints' reaction: a link held by a joint does not yield to the solids as a
// free body would.
std::vector<rigid::Wrench> joint_wrenches(const std::vector<scene::Link> &links,
                                          const Vec3 &gravity, double dt, const Exchange &state,
                                          const std::vector<rigid::LinkState> &after);

// Force and torque about the centre of mass that a constant wrench needs to deliver `impulse`
// over dt.
rigid::Wrench wrench_of(const sph::BoundaryImpulse &impulse, const Vec3 &center_of_mass,
                        double dt);

}  // namespace hydrolink::coupling

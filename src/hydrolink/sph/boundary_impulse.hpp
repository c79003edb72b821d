// Stage after the pressure solves: the impulse the fluid exerted on each boundary owner (static
// walls, each moving body) during the step. It is rebuilt pair by pair from what the velocity
// passes applied (pressure: sum of dt beta_i over every application, see apply_stiffness;
// viscosity: the velocities it saw), so that it is exactly minus the momentum the fluid got from
// each owner's boundary particles: Newton's third law up to round-off.
#pragma once

#include "hydrolink/sph/step_context.hpp"

#include <vector>

namespace hydrolink::sph {

struct BoundaryImpulse {
  Vec3d linear = Vec3d::Zero();   // N s, on the owner
  Vec3d angular = Vec3d::Zero();  // N m s, on the owner, about the world origin
};

// One entry per owner slot (see BoundaryView::owner); deterministic for any thread count.
void sum_boundary_impulses(const StepContext &ctx, std::vector<BoundaryImpulse> &out);

}  // namespace hydrolink::sph

// What a joint has to move, for controller gains that are safe without tuning: the inertia
// about a revolute joint's axis (kg m^2) or the mass along a prismatic joint's axis (kg).
#pragma once

#include "hydrolink/scene/world_config.hpp"

#include <cstddef>

namespace hydrolink::control {

// At the initial pose, with every other joint of the model held rigid: the links beyond the
// joint (its child and what hangs from it) against the rest of the model, reduced as two bodies
// pushing on each other are (I_c I_p / (I_c + I_p)), or the child side alone when the model is
// held by the world. An estimate: a fluid's added mass and the other joints' motion are not in
// it. config.joints[joint] must have one degree of freedom.
double effective_inertia(const scene::WorldConfig &config, std::size_t joint);

}  // namespace hydrolink::control

// Builds the rigid world of a scene: the one place that knows which engines exist. Adding an
// engine (MuJoCo is planned): a folder beside gz/ with a function that builds a RigidWorld from
// the scene::WorldConfig, and its choice here.
#pragma once

#include "hydrolink/rigid/rigid_world.hpp"
#include "hydrolink/scene/world_config.hpp"

#include <memory>

namespace hydrolink::rigid {

// Null when no model moves. Throws InputError when the engine cannot load the world.
std::unique_ptr<RigidWorld> make_rigid_world(const scene::WorldConfig &config);

}  // namespace hydrolink::rigid

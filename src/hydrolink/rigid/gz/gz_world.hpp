// RigidWorld on gz-physics 5 (ignition-physics) with its dartsim plugin, loaded at run time
// from the engine directory of the installed package. The world is built from the compiled world
// alone, written as SDF text for sdf::ConstructSdfWorld (compiled_sdf.hpp); mesh collisions are
// attached afterwards, because dartsim does not build them from SDF.
#pragma once

#include "hydrolink/rigid/rigid_world.hpp"
#include "hydrolink/scene/world_config.hpp"

#include <memory>

namespace hydrolink::rigid {

// Throws InputError when the engine cannot load the world.
std::unique_ptr<RigidWorld> make_gz_world(const scene::WorldConfig &config);

}  // namespace hydrolink::rigid

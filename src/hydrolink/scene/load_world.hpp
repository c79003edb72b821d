// Reads an SDF world and its hydrolink::Fluid plugin element into a WorldConfig.
#pragma once

#include "hydrolink/scene/world_config.hpp"

#include <string>

namespace hydrolink::scene {

// Throws InputError naming file, line and element for anything malformed, missing or out of
// range. Relative paths are made absolute first (sdformat would otherwise load its own spec
// files for names like world.sdf).
WorldConfig load_world(const std::string &path);

}  // namespace hydrolink::scene

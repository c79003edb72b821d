// Reads an SDF world and its hydrolink::Fluid plugin element into a WorldConfig.
#pragma once

#include "hydrolink/scene/world_config.hpp"

#include <optional>
#include <string>

namespace hydrolink::scene {

// Throws InputError naming file, line and element for anything malformed, missing or out of
// range, or for blocks holding more particles than <max_particles> (max_particles, when given,
// in its place: the command line's) or the machine's memory takes. Relative paths are made
// absolute first (sdformat would otherwise load its own spec files for names like world.sdf).
WorldConfig load_world(const std::string &path, std::optional<int> max_particles = {});

}  // namespace hydrolink::scene

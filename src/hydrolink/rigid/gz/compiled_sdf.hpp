// The compiled world (scene::WorldConfig) written back as SDF text for gz-physics, whose dartsim
// plugin builds a world only from sdformat objects and reads friction and bounce from their
// elements, so a DOM made in code would lose them. The text names things by index, never by the
// user's names: model "m<i>" is WorldConfig::models[i], link "l<k>" is links[k], joint "j<j>"
// is joints[j]; every static collision but meshes sits on the one link of static model
// "static", in world coordinates. Meshes are left out: dartsim does not build them from SDF.
#pragma once

#include "hydrolink/scene/world_config.hpp"

#include <cstddef>
#include <string>

namespace hydrolink::rigid::gz {

inline constexpr const char *kStaticModel = "static";
inline constexpr const char *kStaticLink = "ground";
std::string model_name(std::size_t index);
std::string link_name(std::size_t index);
std::string joint_name(std::size_t index);

// Throws InputError naming the joint's file and line when a joint's parent or child is not a
// link of its model.
std::string compiled_sdf(const scene::WorldConfig &config);

}  // namespace hydrolink::rigid::gz

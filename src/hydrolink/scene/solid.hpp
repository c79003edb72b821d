// A <solid> of the plugin: an elastic body (sph/elastic/), any number per world.
//
//   <solid name="beam">
//     <density>1000</density>  <young_modulus>5e6</young_modulus>  ...  sph::kSolidParameters
//     <shape>..</shape>        filled on the fluid's lattice, as a fluid's shapes are; several
//     <attach>                 optional, several: the particles inside are held rigidly
//       <link>model::link</link>  optional: carried by this moving link, which feels them;
//                                 without it they are held in the world (a clamp)
//       <pose>..</pose>        in the link's frame, or the world's; default: identity
//       <geometry>..</geometry>
//     </attach>
//   </solid>
#pragma once

#include "hydrolink/scene/sdf_element.hpp"
#include "hydrolink/scene/world_config.hpp"

namespace hydrolink::scene {

// Throws InputError naming the element for a missing or unknown child or a value out of its
// range (links are resolved once the models are read: scene/load_world.cpp).
SolidConfig read_solid(const PluginElement &solid);

}  // namespace hydrolink::scene

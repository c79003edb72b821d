// The inflow and outflow of a <fluid> (sph/emitter.hpp, sph/sink.hpp):
//
//   <emitter>                              any number
//     <pose>x y z roll pitch yaw</pose>    emits along its own +z; in the link's frame when
//                                          <link> is given, else the world's; default: identity
//     <shape>circle</shape>                circle | box; default: circle
//     <size>0.02</size>                    circle: the diameter; box: "width height" (m);
//                                          at least one particle diameter (2 particle_radius)
//     <speed>1.0</speed>                   m/s, required, > 0
//     <start_time>0</start_time>           s; default 0
//     <end_time>1e9</end_time>             s; default 1e9 (on to the end of the run)
//     <link>model::link</link>             optional: the emitter moves with this link
//   </emitter>
//   <sink>                                 any number; removes the fluid's particles inside
//     <pose>x y z roll pitch yaw</pose>    of the box's centre, world; default: identity
//     <size>x y z</size>                   edge lengths, m, each > 0
//   </sink>
#pragma once

#include "hydrolink/scene/sdf_element.hpp"
#include "hydrolink/scene/world_config.hpp"

namespace hydrolink::scene {

// Throws InputError naming the element for a missing, unknown or out-of-range child.
Emitter read_emitter(const PluginElement &emitter, double particle_radius);
Sink read_sink(const PluginElement &sink);

}  // namespace hydrolink::scene

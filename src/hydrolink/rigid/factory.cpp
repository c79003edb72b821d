#include "hydrolink/rigid/factory.hpp"

#include "hydrolink/rigid/gz/gz_world.hpp"

namespace hydrolink::rigid {

std::unique_ptr<RigidWorld> make_rigid_world(const scene::WorldConfig &config) {
  if (config.links.empty()) return nullptr;
  // gz-physics with DART is the only engine so far.
  return make_gz_world(config);
}

}  // namespace hydrolink::rigid

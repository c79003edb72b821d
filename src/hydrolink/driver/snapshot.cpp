#include "hydrolink/driver/snapshot.hpp"

namespace hydrolink::driver {

io::Snapshot take_snapshot(const World &world) {
  io::Snapshot s;
  s.time = world.fluid.time();
  s.steps = world.fluid.steps();
  s.particles = world.fluid.particles();
  s.emitted = world.flow.state().emitted;
  s.removed = world.flow.state().removed;
  const std::size_t links = world.config.links.size();
  if (world.rigid) {
    world.rigid->read_links(s.links);
    world.rigid->read_joints(s.joints);
  }
  s.wrenches = world.exchange.wrenches;
  s.wrenches.resize(links);  // empty until the first exchange
  s.torque_centers.resize(links);
  for (std::size_t k = 0; k < links && k < world.exchange.links.size(); ++k)
    s.torque_centers[k] = world.exchange.links[k].center_of_mass;
  s.commands = world.exchange.commands;
  return s;
}

}  // namespace hydrolink::driver

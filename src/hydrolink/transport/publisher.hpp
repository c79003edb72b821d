// Live Gazebo transport (ignition-transport 11) topics of a running world: the fluid particles,
// the moving links' poses, the fluid's wrenches on them and world statistics. The simulation
// thread only copies a snapshot; a background thread builds and sends the messages.
//
// Topics, <name> being the world's name:
//   /world/<name>/fluid/particles  ignition.msgs.PointCloudPacked  x y z vx vy vz pressure
//   /world/<name>/pose/info        ignition.msgs.Pose_V            one pose per moving link
//   /world/<name>/fluid/wrench     ignition.msgs.Param_V           one wrench per moving link
//   /world/<name>/stats            ignition.msgs.WorldStatistics
// See publisher.cpp for the layout of each message.
#pragma once

#include "hydrolink/io/snapshot.hpp"
#include "hydrolink/scene/world_config.hpp"

#include <memory>

namespace hydrolink::transport {

class Publisher {
 public:
  // Advertises the topics and starts the background thread. Throws InputError when the
  // world's name cannot be part of a topic name.
  explicit Publisher(const scene::WorldConfig &config);
  // Sends the last snapshot handed over if it is still waiting, then stops the thread.
  ~Publisher();
  Publisher(const Publisher &) = delete;
  Publisher &operator=(const Publisher &) = delete;

  // Called on the simulation thread (one thread at a time) at the publishing rate; returns
  // without waiting. A snapshot the background thread has not picked up yet is replaced by this
  // one.
  void publish(std::shared_ptr<const io::Snapshot> snapshot, double real_time_factor);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace hydrolink::transport

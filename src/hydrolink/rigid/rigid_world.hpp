// The rigid-body engine behind the fluid: one implementation per engine (gz-physics with DART
// first). Links are those of scene::WorldConfig::links, joints those of its joints, in order.
#pragma once

#include "hydrolink/rigid/link_state.hpp"

#include <span>
#include <vector>

namespace hydrolink::rigid {

class RigidWorld {
 public:
  virtual ~RigidWorld() = default;
  virtual void read_links(std::vector<LinkState> &out) const = 0;
  // Joints without a degree of freedom read as zero.
  virtual void read_joints(std::vector<JointState> &out) const = 0;
  // One step of h (at most max_step()) with wrenches[k] on link k and efforts[j] on joint j
  // (no joint effort when efforts is empty). Engines clear applied forces after a step.
  virtual void step(double h, std::span<const Wrench> wrenches,
                    std::span<const double> efforts) = 0;
  virtual double max_step() const = 0;  // SDF <physics><max_step_size>
  virtual double time() const = 0;

  // The engine's whole state as numbers, for checkpoints: a world built from the same config
  // and given restore_state(save_state()) steps on bit for bit as this one does.
  virtual std::vector<double> save_state() const = 0;
  // Throws std::invalid_argument when `state` does not fit this world.
  virtual void restore_state(std::span<const double> state) = 0;
};

}  // namespace hydrolink::rigid

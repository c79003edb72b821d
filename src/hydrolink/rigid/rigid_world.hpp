// The rigid-body engine behind the fluid: one implementation per engine (gz-physics with DART
// first). Links are those of scene::WorldConfig::links, in that order.
#pragma once

#include "hydrolink/rigid/link_state.hpp"

#include <span>
#include <vector>

namespace hydrolink::rigid {

class RigidWorld {
 public:
  virtual ~RigidWorld() = default;
  virtual void read_links(std::vector<LinkState> &out) const = 0;
  // Advances by dt in equal steps no longer than the world's <max_step_size>, applying
  // wrenches[k] to link k on every one of them (engines clear applied forces after a step).
  virtual void advance(double dt, std::span<const Wrench> wrenches) = 0;
  virtual double time() const = 0;
};

}  // namespace hydrolink::rigid

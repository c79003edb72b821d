// The rigid world's inputs since t = 0: per exchange its time step and the fluid's wrench on
// every link. A checkpoint restores the rigid world by replaying them on a freshly built one,
// because DART keeps state that gz-physics does not expose: set back to the same positions and
// velocities, its next step still differs in the last bits. Replaying the same inputs from the
// same start gives the same bits, and recomputes the controllers' efforts on the way (so a
// controller with state of its own is restored too).
#pragma once

#include "hydrolink/coupling/exchange.hpp"

#include <span>
#include <vector>

namespace hydrolink::coupling {

class RigidLog {
 public:
  explicit RigidLog(std::size_t links = 0, std::vector<double> entries = {});

  void record(double dt, std::span<const rigid::Wrench> wrenches);
  // Steps side's rigid world (as built, at t = 0) through every recorded exchange, leaving in
  // state what the last one left (wrenches, joint states, commands).
  void replay(const RigidSide &side, Exchange &state) const;

  std::size_t exchanges() const { return entries_.size() / stride(); }
  // Flat: per exchange dt, then force and torque (x, y, z each) per link.
  const std::vector<double> &entries() const { return entries_; }

 private:
  std::size_t stride() const { return 1 + 6 * links_; }
  std::size_t links_;
  std::vector<double> entries_;
};

}  // namespace hydrolink::coupling

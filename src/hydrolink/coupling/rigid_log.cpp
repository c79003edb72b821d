#include "hydrolink/coupling/rigid_log.hpp"

#include <stdexcept>

namespace hydrolink::coupling {

RigidLog::RigidLog(std::size_t links, std::vector<double> entries)
    : links_(links), entries_(std::move(entries)) {
  if (entries_.size() % stride() != 0)
    throw std::invalid_argument("the rigid-body log does not match the world's links");
}

void RigidLog::record(double dt, std::span<const rigid::Wrench> wrenches) {
  entries_.push_back(dt);
  for (const rigid::Wrench &w : wrenches) {
    entries_.insert(entries_.end(), w.force.data(), w.force.data() + 3);
    entries_.insert(entries_.end(), w.torque.data(), w.torque.data() + 3);
  }
}

void RigidLog::replay(const RigidSide &side, Exchange &state) const {
  state.wrenches.resize(links_);
  for (std::size_t at = 0; at < entries_.size(); at += stride()) {
    const double *e = entries_.data() + at + 1;
    for (rigid::Wrench &w : state.wrenches) {
      w.force = Vec3(e[0], e[1], e[2]);
      w.torque = Vec3(e[3], e[4], e[5]);
      e += 6;
    }
    advance_rigid(side, entries_[at], state);
  }
}

}  // namespace hydrolink::coupling

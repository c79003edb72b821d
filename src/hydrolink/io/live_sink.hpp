// Someone watching a run as it goes (the browser viewer of `hydrolink run --view`). The run loop
// offers it snapshots between steps and lets it hold the run paused; nothing it does changes
// what the run computes.
#pragma once

#include "hydrolink/io/snapshot.hpp"

#include <atomic>
#include <memory>

namespace hydrolink::io {

class LiveSink {
 public:
  virtual ~LiveSink() = default;
  // Offers per wall-clock second at most.
  virtual double rate() const = 0;
  // False while nobody watches: the run then takes no snapshot for it.
  virtual bool watched() const = 0;
  // The newest state; returns without waiting for any watcher.
  virtual void offer(std::shared_ptr<const io::Snapshot> snapshot, double real_time_factor) = 0;
  // True once a watcher has asked for a pause: the run then offers the state it stopped at
  // (the newest offer may be older) and waits.
  virtual bool paused() const = 0;
  // Returns when the run is not paused by a watcher, or when `interrupt` (may be null) is set.
  virtual void wait_while_paused(const std::atomic<bool> *interrupt) = 0;
};

}  // namespace hydrolink::io

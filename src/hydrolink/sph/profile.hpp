// Wall-clock seconds per named stage, summed over a run (as MuJoCo's d->timer and Box2D's
// b2Profile): where the time of a step goes. Stages are added once, in the order the step runs
// them; timing one is a lambda around the stage's call.
#pragma once

#include <chrono>
#include <cstddef>
#include <string>
#include <utility>
#include <vector>

namespace hydrolink::sph {

class Profile {
 public:
  using Entry = std::pair<std::string, double>;  // stage name, seconds

  // Index of a new stage, to time it with.
  std::size_t add(std::string name) {
    entries_.emplace_back(std::move(name), 0.0);
    return entries_.size() - 1;
  }

  template <class F>
  decltype(auto) time(std::size_t stage, F &&f) {
    const Timer timer(entries_[stage].second);
    return f();
  }

  const std::vector<Entry> &entries() const { return entries_; }

 private:
  // Adds the time from its construction to its destruction, also when the stage throws.
  class Timer {
   public:
    explicit Timer(double &seconds) : seconds_(seconds), start_(Clock::now()) {}
    ~Timer() { seconds_ += std::chrono::duration<double>(Clock::now() - start_).count(); }
    Timer(const Timer &) = delete;
    Timer &operator=(const Timer &) = delete;

   private:
    using Clock = std::chrono::steady_clock;
    double &seconds_;
    Clock::time_point start_;
  };

  std::vector<Entry> entries_;
};

}  // namespace hydrolink::sph

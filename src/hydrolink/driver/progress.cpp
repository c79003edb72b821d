#include "hydrolink/driver/progress.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <cstdio>

namespace hydrolink::driver {

Progress::Progress(bool enabled, double end_time, std::size_t particles)
    : enabled_(enabled), end_time_(end_time), particles_(particles) {}

bool Progress::stderr_is_terminal() { return isatty(fileno(stderr)) != 0; }

void Progress::update(double sim_time, double wall_seconds) {
  if (!enabled_) return;
  const auto now = std::chrono::steady_clock::now();
  if (drawn_ && now - last_ < std::chrono::milliseconds(500)) return;
  last_ = now;
  drawn_ = true;
  const double rtf = wall_seconds > 0.0 ? sim_time / wall_seconds : 0.0;
  const double eta = rtf > 0.0 ? (end_time_ - sim_time) / rtf : 0.0;
  fmt::print(stderr,
             "\r  t = {:.3f} / {:.3f} s   real-time factor {:.3g}   {} particles   ETA {}m{:02d}s ",
             sim_time, end_time_, rtf, particles_, static_cast<int>(eta) / 60,
             static_cast<int>(eta) % 60);
  std::fflush(stderr);
}

void Progress::finish() {
  if (enabled_ && drawn_) fmt::print(stderr, "\n");
}

}  // namespace hydrolink::driver

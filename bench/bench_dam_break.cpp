// Throughput of a whole simulation: runs a world in memory (no output) and prints fluid
// particle-steps per second, simulated seconds per wall second, solver iterations, density
// error, peak memory per particle and the seconds of each stage.
//   bench_dam_break WORLD [SECONDS [PUBLISH_RATE]]
// SECONDS defaults to the world's <end_time>; PUBLISH_RATE (per wall-clock second) turns on the
// gz-transport topics, to measure what publishing costs.
#include "hydrolink/driver/build.hpp"
#include "hydrolink/driver/run.hpp"
#include "hydrolink/input_error.hpp"
#include "hydrolink/scene/load_world.hpp"

#include <fmt/format.h>
#include <omp.h>
#include <sys/resource.h>

#include <cstdlib>
#include <exception>

int main(int argc, char **argv) {
  using namespace hydrolink;
  if (argc < 2) {
    fmt::print(stderr, "usage: bench_dam_break WORLD [SECONDS [PUBLISH_RATE]]\n");
    return 2;
  }
  try {
    const scene::WorldConfig config = scene::load_world(argv[1]);
    auto world = driver::build_world(config);
    driver::RunOptions options;
    options.end_time = argc > 2 ? std::atof(argv[2]) : config.end_time;
    options.write_frames = false;
    options.publish_rate = argc > 3 ? std::atof(argv[3]) : 0.0;
    const driver::RunTotals t = driver::run(*world, options);
    rusage usage{};
    getrusage(RUSAGE_SELF, &usage);
    const double n = static_cast<double>(world->fluid.particles().size());
    const double steps = static_cast<double>(t.steps);
    fmt::print("world                      {}\n", config.name);
    fmt::print("threads                    {}\n", omp_get_max_threads());
    fmt::print("solver                     {}\n", world->fluid.solver().name());
    fmt::print("publishing                 {}\n",
               options.publish_rate > 0 ? fmt::format("{} per second", options.publish_rate)
                                        : std::string("off"));
    fmt::print("fluid particles            {}\n", world->fluid.particles().size());
    fmt::print("boundary particles         {}\n", world->boundary.size());
    fmt::print("steps                      {} for {:.3f} s simulated\n", t.steps, t.sim_time);
    fmt::print("wall time                  {:.2f} s ({:.1f} ms per step)\n", t.wall_time,
               1e3 * t.wall_time / steps);
    fmt::print("particle-steps per second  {:.3f} M\n", n * steps / t.wall_time / 1e6);
    fmt::print("simulated s per wall s     {:.4f}\n", t.sim_time / t.wall_time);
    fmt::print("coupling                   {:.2f} s, {:.1f} % of the wall time ({} moving links)\n",
               world->exchange.coupling_seconds(),
               100.0 * world->exchange.coupling_seconds() / t.wall_time, config.links.size());
    fmt::print("density iterations         {:.2f} per step\n", t.density_iterations / steps);
    fmt::print("divergence iterations      {:.2f} per step\n", t.divergence_iterations / steps);
    fmt::print("mean density error         {:.4f} %\n", 100.0 * t.density_error_sum / steps);
    fmt::print("peak memory                {:.0f} MiB, {:.0f} bytes per fluid particle\n",
               usage.ru_maxrss / 1024.0, usage.ru_maxrss * 1024.0 / n);
    // Where the time goes; all but the output add up to the wall time.
    double staged = 0.0;
    fmt::print("stages (s, % of the wall time)\n");
    for (const auto &[name, seconds] : driver::stage_times(*world, t)) {
      fmt::print("  {:<24} {:8.3f} {:6.1f} %\n", name, seconds, 100.0 * seconds / t.wall_time);
      if (name != "output") staged += seconds;
    }
    fmt::print("  {:<24} {:8.3f} {:6.1f} %\n", "sum", staged, 100.0 * staged / t.wall_time);
    return 0;
  } catch (const InputError &e) {
    fmt::print(stderr, "error: {}\n", e.what());
    return 2;
  } catch (const std::exception &e) {
    fmt::print(stderr, "error: {}\n", e.what());
    return 3;
  }
}

#include "hydrolink/scene/particle_budget.hpp"

#include "hydrolink/input_error.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <fstream>
#include <sstream>

namespace hydrolink::scene {
namespace {

// Peak memory per fluid particle, measured: dam_break_7k and dam_break_59k peak at 55 and 103 MB
// (particles, neighbour lists, solver state, boundary), about 0.9 kB per fluid particle more.
// The walls' boundary particles come on top; they scale with the walls' area, not the fluid's.
constexpr double kBytesPerParticle = 1000.0;

// Bytes of memory the machine can still give (Linux: MemAvailable); 0 when unknown.
double available_memory() {
  std::ifstream meminfo("/proc/meminfo");
  for (std::string line; std::getline(meminfo, line);) {
    std::istringstream words(line);
    std::string key;
    double kb = 0.0;
    if (words >> key >> kb && key == "MemAvailable:") return kb * 1024.0;
  }
  const long pages = sysconf(_SC_AVPHYS_PAGES), page = sysconf(_SC_PAGESIZE);
  return pages > 0 && page > 0 ? static_cast<double>(pages) * static_cast<double>(page) : 0.0;
}

}  // namespace

Vec3 lattice_points(const Block &block, double d) {
  return ((block.max - block.min) / d + Vec3::Constant(1e-6)).array().floor();
}

void check_particle_budget(const WorldConfig &config) {
  const double radius = config.particle_radius();
  double count = 0.0;
  for (const FluidPhase &fluid : config.fluids) {
    for (const Block &b : fluid.blocks) count += lattice_points(b, 2.0 * radius).prod();
    for (const FluidShape &s : fluid.shapes) count += lattice_points(s.bounds, 2.0 * radius).prod();
  }
  const double bytes = count * kBytesPerParticle;
  const std::string holds = fmt::format(
      "the fluid blocks and shapes hold up to {:.4g} particles at particle_radius {} m, about "
      "{:.3g} GB of memory",
      count, radius, bytes / 1e9);
  if (count > static_cast<double>(config.max_particles)) {
    const bool given = !config.max_particles_location.empty();
    throw InputError(fmt::format(
        "{}: <max_particles>: {}, more than max_particles = {} (raise it with <max_particles> or "
        "--max-particles)",
        given ? config.max_particles_location : config.plugin_location, holds,
        config.max_particles));
  }
  if (const double available = available_memory(); available > 0.0 && bytes > available)
    throw InputError(fmt::format("{}: <plugin>: {}; this machine has {:.3g} GB available",
                                 config.plugin_location, holds, available / 1e9));
}

}  // namespace hydrolink::scene

#include "hydrolink/driver/build.hpp"

#include "hydrolink/boundary/sampling.hpp"
#include "hydrolink/rigid/factory.hpp"
#include "hydrolink/input_error.hpp"

#include <fmt/format.h>

#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>
#include <unistd.h>

namespace hydrolink::driver {
namespace {

// Peak memory per fluid particle, measured: dam_break_7k and dam_break_59k peak at 55 and 103 MB
// (particles, neighbour lists, solver state, boundary), about 0.9 kB per fluid particle more.
// The walls' boundary particles come on top; they scale with the walls' area, not the fluid's.
constexpr double kBytesPerParticle = 1000.0;

// Lattice points of a block on each axis (doubles: a mistyped block may hold more than an int
// counts).
Vec3 lattice_points(const scene::Block &b, double d) {
  return ((b.max - b.min) / d + Vec3::Constant(1e-6)).array().floor();
}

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

// Refuses, before any particle is made, a world whose blocks hold more particles than
// max_particles or than the machine's memory takes.
void check_particle_budget(const scene::WorldConfig &config, double radius) {
  double count = 0.0;
  for (const scene::FluidPhase &fluid : config.fluids)
    for (const scene::Block &b : fluid.blocks) count += lattice_points(b, 2.0 * radius).prod();
  const double bytes = count * kBytesPerParticle;
  const std::string holds = fmt::format(
      "the fluid blocks hold {:.4g} particles at particle_radius {} m, about {:.3g} GB of memory",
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

// Fills each block with particles on a cubic lattice of spacing 2 r, the outer ones a radius
// inside the block's faces. Masses make the lattice's SPH density exactly the rest density, so
// a block starts at rest whatever the kernel.
sph::FluidParticles fill_blocks(const scene::WorldConfig &config, const sph::AnyKernel &kernel,
                                double radius) {
  sph::FluidParticles p;
  const double d = 2.0 * radius;
  const double volume = 1.0 / sph::lattice_sum(kernel, d);
  for (std::size_t phase = 0; phase < config.fluids.size(); ++phase) {
    const scene::FluidPhase &fluid = config.fluids[phase];
    const auto mass = static_cast<float>(fluid.density() * volume);
    for (const scene::Block &b : fluid.blocks) {
      const Eigen::Vector3i n = lattice_points(b, d).cast<int>();
      for (int i = 0; i < n.x(); ++i)
        for (int j = 0; j < n.y(); ++j)
          for (int k = 0; k < n.z(); ++k) {
            const Vec3 x =
                b.min + Vec3(radius + i * d, radius + j * d, radius + k * d);
            p.add(x.cast<float>(), mass, static_cast<float>(fluid.density()),
                  static_cast<float>(fluid.viscosity()), static_cast<std::uint8_t>(phase));
          }
    }
  }
  return p;
}

// Lattice points inside a collision (poses in world coordinates), or closer to its surface
// than half a radius.
std::size_t remove_overlaps(sph::FluidParticles &p, const std::vector<scene::Collision> &shapes,
                            double radius) {
  std::vector<bool> remove(p.size(), false);
  std::vector<boundary::ShapeDistance> distance;
  for (const scene::Collision &c : shapes) distance.emplace_back(c.shape);
  std::size_t count = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Vec3 x = p.x[i].cast<double>();
    for (std::size_t k = 0; k < shapes.size(); ++k)
      if (distance[k](shapes[k].pose.inverse() * x, 0.5 * radius) < 0.5 * radius) {
        remove[i] = true;
        ++count;
        break;
      }
  }
  if (count > 0) p.remove_if(remove);
  return count;
}

// The links' collisions at their initial poses, in world coordinates.
std::vector<scene::Collision> link_collisions(const std::vector<scene::Link> &links) {
  std::vector<scene::Collision> out;
  for (const scene::Link &l : links)
    for (scene::Collision c : l.collisions) {
      c.pose = l.pose * c.pose;
      out.push_back(std::move(c));
    }
  return out;
}

// The solver checks that it can run the model (e.g. WCSPH's time step against min_time_step);
// its errors name the element, and here gain the plugin's location.
sph::Simulation make_simulation(const scene::WorldConfig &config, sph::FluidModel model,
                                sph::FluidParticles particles) {
  try {
    return sph::Simulation(std::move(model), std::move(particles));
  } catch (const InputError &e) {
    throw InputError(config.plugin_location + ": " + e.what());
  }
}

}  // namespace

std::unique_ptr<World> build_world(const scene::WorldConfig &config) {
  sph::FluidModel model = sph::make_fluid_model(config.parameters, config.gravity.cast<float>());
  const double r = config.particle_radius();
  check_particle_budget(config, r);
  sph::FluidParticles particles = fill_blocks(config, model.kernel, r);
  const std::size_t removed_by_walls = remove_overlaps(particles, config.static_collisions, r);
  const std::size_t removed_by_links = remove_overlaps(particles, link_collisions(config.links), r);
  if (particles.size() == 0)
    throw InputError(
        fmt::format("{}: <fluid>: the blocks hold no particle (each block must be at least 2 * "
                    "particle_radius = {} m on every axis and not inside a collision)",
                    config.file, 2.0 * r));
  if (config.links.size() >= std::numeric_limits<std::uint16_t>::max())
    throw InputError(fmt::format("{}: {} moving links, at most {} are supported",
                                        config.file, config.links.size(),
                                        std::numeric_limits<std::uint16_t>::max() - 1));
  const double spacing = kBoundarySpacing * 2.0 * r;
  boundary::BoundarySet boundary(
      boundary::StaticBoundary(config.static_collisions, 2.0 * r, spacing, model.kernel),
      boundary::MovingBoundary(config.links, 2.0 * r, spacing, model.kernel));
  control::Controllers controllers(config);
  std::unique_ptr<rigid::RigidWorld> rigid = rigid::make_rigid_world(config);
  auto world =
      std::unique_ptr<World>(new World{config,
                                       std::move(boundary),
                                       make_simulation(config, std::move(model), std::move(particles)),
                                       std::move(rigid),
                                       std::move(controllers),
                                       {},
                                       removed_by_walls,
                                       removed_by_links});
  // Boundaries in place before the first step, for `info` and the first frame.
  if (world->rigid) {
    world->rigid->read_links(world->exchange.links);
    world->rigid->read_joints(world->exchange.joints);
  }
  world->boundary.update(world->exchange.links, world->fluid.particles().x);
  return world;
}

}  // namespace hydrolink::driver

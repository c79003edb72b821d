#include "hydrolink/driver/build.hpp"

#include "hydrolink/boundary/sampling.hpp"
#include "hydrolink/boundary/wall_friction.hpp"
#include "hydrolink/input_error.hpp"
#include "hydrolink/rigid/factory.hpp"
#include "hydrolink/scene/particle_budget.hpp"
#include "hydrolink/sph/time_step.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <functional>
#include <limits>
#include <numeric>
#include <optional>

namespace hydrolink::driver {
namespace {

// The mass of one particle of `fluid` on the lattice of spacing 2 r.
float particle_mass(const scene::FluidPhase &fluid, const sph::AnyKernel &kernel, double radius) {
  return static_cast<float>(fluid.density() / sph::lattice_sum(kernel, 2.0 * radius));
}

// The points of the cubic lattice of spacing 2 r over `b`, the outer ones a radius inside its
// faces, that `keep` accepts.
template <class Keep>
std::vector<Vec3> lattice_points(const scene::Block &b, double radius, const Keep &keep) {
  const double d = 2.0 * radius;
  const Eigen::Vector3i n = scene::lattice_points(b, d).cast<int>();
  std::vector<Vec3> out;
  for (int i = 0; i < n.x(); ++i)
    for (int j = 0; j < n.y(); ++j)
      for (int k = 0; k < n.z(); ++k) {
        const Vec3 x = b.min + Vec3(radius + i * d, radius + j * d, radius + k * d);
        if (keep(x)) out.push_back(x);
      }
  return out;
}

// Whether a lattice point (world frame) lies inside `shape` placed at `pose`.
auto inside(const scene::Shape &shape, const scene::Pose &pose, double radius) {
  return [distance = boundary::ShapeDistance(shape), to_local = pose.inverse(),
          radius](const Vec3 &x) { return distance(to_local * x, 2.0 * radius) < 0.0; };
}

// The points of the same lattice over a shape's bounding box that lie inside it: their cells
// hold the shape's volume (a lattice aligned with a box's faces fills it as the block of that
// box), and the outermost sit a radius inside its surface on average.
std::vector<Vec3> shape_points(const scene::FluidShape &s, double radius) {
  return lattice_points(s.bounds, radius, inside(s.shape, s.pose, radius));
}

// Fills each block and each shape with particles on the lattice. Masses make the lattice's SPH
// density exactly the rest density, so a fluid starts at rest whatever the kernel.
sph::FluidParticles fill_fluids(const scene::WorldConfig &config, const sph::AnyKernel &kernel,
                                double radius) {
  sph::FluidParticles p;
  for (std::size_t phase = 0; phase < config.fluids.size(); ++phase) {
    const scene::FluidPhase &fluid = config.fluids[phase];
    const float mass = particle_mass(fluid, kernel, radius);
    const auto add = [&](const std::vector<Vec3> &points, const Vec3 &velocity) {
      for (const Vec3 &x : points) {
        p.add(x.cast<float>(), mass, static_cast<float>(fluid.density()),
              static_cast<float>(fluid.viscosity()), static_cast<std::uint8_t>(phase));
        p.v.back() = velocity.cast<float>();
      }
    };
    for (const scene::Block &b : fluid.blocks)
      add(lattice_points(b, radius, [](const Vec3 &) { return true; }), b.velocity);
    for (const scene::FluidShape &s : fluid.shapes) add(shape_points(s, radius), s.bounds.velocity);
  }
  return p;
}

// Whether a point lies inside one of `shapes` or within half a radius of it: a particle there
// overlaps the shape's boundary particles.
auto overlapping(const std::vector<scene::Collision> &shapes, double radius) {
  std::vector<std::pair<boundary::ShapeDistance, scene::Pose>> distance;
  for (const scene::Collision &c : shapes) distance.emplace_back(c.shape, c.pose.inverse());
  return [distance = std::move(distance), radius](const Vec3 &x) {
    return std::any_of(distance.begin(), distance.end(), [&](const auto &d) {
      return d.first(d.second * x, 0.5 * radius) < 0.5 * radius;
    });
  };
}

// Who holds each of a solid's lattice points: kFree, kWorld (a clamp) or the index of the link
// that carries it; the first <attach> whose region holds a point takes it. Throws InputError for
// a region that holds no point.
constexpr int kFree = -2, kWorld = -1;

std::vector<int> holders(const scene::SolidConfig &solid, const std::vector<scene::Link> &links,
                         const std::vector<Vec3> &points, double radius) {
  std::vector<int> out(points.size(), kFree);
  for (const scene::SolidAttachment &a : solid.attachments) {
    const bool carried = a.link_index >= 0;
    const auto in_region =
        inside(a.shape, carried ? links[a.link_index].pose * a.pose : a.pose, radius);
    std::size_t count = 0;
    for (std::size_t i = 0; i < points.size(); ++i)
      if (in_region(points[i])) {
        if (out[i] == kFree) out[i] = carried ? a.link_index : kWorld;
        ++count;
      }
    if (count == 0)
      throw InputError(fmt::format("{}: <attach>: the region holds no particle of solid '{}'",
                                   a.location, solid.name));
  }
  return out;
}

// The links' collisions at their initial poses, in world coordinates, less those of the links
// `skip` names.
std::vector<scene::Collision> link_collisions(
    const std::vector<scene::Link> &links,
    const std::function<bool(std::size_t)> &skip = [](std::size_t) { return false; }) {
  std::vector<scene::Collision> out;
  for (std::size_t l = 0; l < links.size(); ++l)
    if (!skip(l))
      for (scene::Collision c : links[l].collisions) {
        c.pose = links[l].pose * c.pose;
        out.push_back(std::move(c));
      }
  return out;
}

struct Solids {
  sph::ElasticSolids solids;
  coupling::SolidCarriage carriage;
  std::vector<boundary::WallContact::Carrier> carriers;
};

// The collisions a solid's free particles must not start in: the static walls and the links
// that do not carry it (at their initial poses, in world coordinates).
std::vector<scene::Collision> walls_of(const scene::WorldConfig &config,
                                       const scene::SolidConfig &solid) {
  std::vector<scene::Collision> out = config.static_collisions;
  for (scene::Collision &c : link_collisions(config.links, [&](std::size_t l) {
         return std::any_of(
             solid.attachments.begin(), solid.attachments.end(),
             [&](const scene::SolidAttachment &a) { return a.link_index == int(l); });
       }))
    out.push_back(std::move(c));
  return out;
}

// Each solid's shapes on the fluid's lattice, its particles inside an <attach> region held in
// the world or carried by a link. Free particles that start in a static wall or a link other
// than their carriers are removed, with a warning: the walls would throw them out at the first
// step.
Solids make_solids(const scene::WorldConfig &config, const sph::AnyKernel &kernel, double radius,
                   std::vector<std::string> &warnings) {
  std::vector<sph::ElasticSolids::Body> bodies;
  std::vector<Vec3> rest, velocity;
  std::vector<std::uint8_t> held;
  std::vector<coupling::SolidCarriage::Carried> carried;
  std::vector<boundary::WallContact::Carrier> carriers;
  for (const scene::SolidConfig &solid : config.solids) {
    const std::vector<scene::Collision> walls = walls_of(config, solid);
    const auto in_a_wall = overlapping(walls, radius);
    const auto body = static_cast<std::uint32_t>(bodies.size());
    for (const scene::SolidAttachment &a : solid.attachments)
      if (a.link_index >= 0) carriers.push_back({body, static_cast<std::uint32_t>(a.link_index)});
    std::vector<Vec3> points, speeds;
    for (const scene::FluidShape &s : solid.shapes)
      for (const Vec3 &x : shape_points(s, radius)) {
        points.push_back(x);
        speeds.push_back(s.bounds.velocity);
      }
    const std::vector<int> holder = holders(solid, config.links, points, radius);
    const std::size_t first = rest.size();
    for (std::size_t i = 0; i < points.size(); ++i) {
      if (holder[i] == kFree && in_a_wall(points[i])) continue;
      if (holder[i] >= 0)
        carried.push_back({static_cast<std::uint32_t>(rest.size()),
                           static_cast<std::uint32_t>(holder[i]),
                           config.links[holder[i]].pose.inverse() * points[i]});
      rest.push_back(points[i]);
      velocity.push_back(speeds[i]);
      held.push_back(holder[i] != kFree);
    }
    if (rest.size() == first)
      throw InputError(
          fmt::format("{}: <solid>: solid '{}' holds no particle (its shapes must be at "
                      "least 2 * particle_radius = {} m on every axis, outside static walls "
                      "and links)",
                      solid.location, solid.name, 2.0 * radius));
    if (const std::size_t removed = points.size() - (rest.size() - first); removed > 0)
      warnings.push_back(fmt::format(
          "{}: <solid>: {} of the {} particles of solid '{}' start inside a static collision "
          "or a link and were removed",
          solid.location, removed, points.size(), solid.name));
    const ParameterValues &m = solid.material;
    bodies.push_back({solid.name, first, rest.size() - first, m.number(sph::kSolidDensity),
                      m.number(sph::kYoungModulus), m.number(sph::kPoissonRatio),
                      m.number(sph::kSolidDamping), m.number(sph::kZeroEnergyStiffness),
                      m.number(sph::kSolidTolerance), m.number(sph::kGridDamping),
                      m.number(sph::kStepDissipation), m.number(sph::kSolidFriction),
                      m.number(sph::kCreepSpeed)});
  }
  if (rest.empty()) return {};
  sph::ElasticSolids solids(std::move(bodies), std::move(rest), std::move(velocity),
                            std::move(held), 2.0 * radius, kernel);
  coupling::SolidCarriage carriage(std::move(carried), solids, config.links);
  return {std::move(solids), std::move(carriage), std::move(carriers)};
}

// Lattice points inside a collision (poses in world coordinates), or closer to its surface
// than half a radius.
std::size_t remove_overlaps(sph::FluidParticles &p, const std::vector<scene::Collision> &shapes,
                            double radius) {
  std::vector<bool> remove(p.size(), false);
  const auto in_a_shape = overlapping(shapes, radius);
  std::size_t count = 0;
  for (std::size_t i = 0; i < p.size(); ++i)
    if (in_a_shape(p.x[i].cast<double>())) {
      remove[i] = true;
      ++count;
    }
  if (count > 0) {
    p.remove_if(remove);
    // The lattice's ids stay 0 .. n - 1.
    std::iota(p.id.begin(), p.id.end(), 0);
  }
  return count;
}

// The escape floor escape_depth below the lowest of the static walls' and the links' boundary
// particles, the fluid and the emitters' openings at the start. None without gravity, without
// static walls, or with a static plane that does not face up: then the world has no bottom.
std::optional<sph::EscapeFloor> escape_floor(const scene::WorldConfig &config,
                                             const sph::BoundaryView &boundary,
                                             std::span<const Vec3f> fluid, double radius) {
  if (config.gravity.norm() == 0.0 || config.static_collisions.empty()) return std::nullopt;
  const Vec3 up = -config.gravity.normalized();
  double lowest = std::numeric_limits<double>::infinity();
  const auto lower = [&](const Vec3 &x) { lowest = std::min(lowest, up.dot(x)); };
  // Planes are sampled only where the fluid comes near, so they count by their own height.
  for (const scene::Collision &c : config.static_collisions)
    if (const auto *plane = std::get_if<scene::Plane>(&c.shape)) {
      if ((c.pose.linear() * plane->normal).dot(up) < 1.0 - 1e-9) return std::nullopt;
      lower(c.pose.translation());
    }
  for (const Vec3f &x : boundary.x) lower(x.cast<double>());
  for (const Vec3f &x : fluid) lower(x.cast<double>());
  for (const scene::FluidPhase &f : config.fluids)
    for (const scene::Emitter &e : f.emitters)
      lower(e.link_index < 0 ? e.pose.translation()
                             : (config.links[e.link_index].pose * e.pose).translation());
  const double depth = config.escape_depth > 0.0 ? config.escape_depth : 4.0 * radius;
  return sph::EscapeFloor{up, lowest - depth};
}

// Each fluid's emitters, on the lattice its blocks are filled on, its sinks and the escape
// floor.
coupling::EmittersAndSinks make_flow(const scene::WorldConfig &config,
                                     const sph::AnyKernel &kernel, double radius,
                                     std::optional<sph::EscapeFloor> floor) {
  std::vector<coupling::EmittersAndSinks::Emitter> emitters;
  std::vector<sph::SinkModel> sinks;
  for (std::size_t phase = 0; phase < config.fluids.size(); ++phase) {
    const scene::FluidPhase &fluid = config.fluids[phase];
    for (const scene::Emitter &e : fluid.emitters) {
      const auto opening = e.opening == scene::Emitter::Opening::box
                               ? sph::EmitterModel::Opening::box
                               : sph::EmitterModel::Opening::circle;
      sph::EmitterModel m =
          sph::make_emitter(opening, e.size, 2.0 * radius, particle_mass(fluid, kernel, radius),
                            static_cast<float>(fluid.density()));
      m.speed = e.speed;
      m.start_time = e.start_time;
      m.end_time = e.end_time;
      m.viscosity = static_cast<float>(fluid.viscosity());
      m.phase = static_cast<std::uint8_t>(phase);
      emitters.push_back({std::move(m), e.pose, e.link_index});
    }
    for (const scene::Sink &s : fluid.sinks)
      sinks.push_back({s.pose.inverse(), 0.5 * s.size, static_cast<std::uint8_t>(phase)});
  }
  return {std::move(emitters), std::move(sinks), floor,
          static_cast<std::size_t>(config.max_particles)};
}

// The solids' shapes, in world coordinates: the fluid's lattice points they overlap go.
std::vector<scene::Collision> solid_shapes(const std::vector<scene::SolidConfig> &solids) {
  std::vector<scene::Collision> out;
  for (const scene::SolidConfig &solid : solids)
    for (const scene::FluidShape &s : solid.shapes) {
      scene::Collision c;
      c.pose = s.pose;
      c.shape = s.shape;
      out.push_back(std::move(c));
    }
  return out;
}

// The solids' particles as boundary particles of the fluid, each owned by its solid.
boundary::SolidBoundary solid_boundary(const sph::ElasticSolids &solids,
                                       const sph::AnyKernel &kernel, double radius) {
  if (solids.empty()) return {};
  std::vector<std::uint16_t> body(solids.body_of().begin(), solids.body_of().end());
  return boundary::SolidBoundary(std::move(body), 2.0 * radius, kernel);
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
  for (const scene::FluidPhase &f : config.fluids) {
    model.materials.push_back({static_cast<float>(f.density()), static_cast<float>(f.viscosity()),
                               static_cast<float>(f.boundary_viscosity()),
                               static_cast<float>(f.surface_tension()),
                               static_cast<float>(f.vorticity())});
  }
  if (config.air.present)
    model.air = {true, static_cast<float>(config.air.values.number(sph::kAirDensity)),
                 static_cast<float>(config.air.values.number(sph::kAirViscosity)),
                 config.air.velocity.cast<float>()};
  const double r = config.particle_radius();
  sph::FluidParticles particles = fill_fluids(config, model.kernel, r);
  const std::size_t removed_by_walls = remove_overlaps(particles, config.static_collisions, r);
  const std::size_t removed_by_links = remove_overlaps(particles, link_collisions(config.links), r);
  const std::size_t removed_by_solids = remove_overlaps(particles, solid_shapes(config.solids), r);
  const bool emitters = std::any_of(config.fluids.begin(), config.fluids.end(),
                                    [](const scene::FluidPhase &f) { return !f.emitters.empty(); });
  if (particles.size() == 0 && !emitters && config.solids.empty())
    throw InputError(
        fmt::format("{}: <fluid>: the blocks hold no particle (each block must be at least 2 * "
                    "particle_radius = {} m on every axis and not inside a collision)",
                    config.file, 2.0 * r));
  if (config.links.size() + config.solids.size() >= std::numeric_limits<std::uint16_t>::max())
    throw InputError(fmt::format("{}: {} moving links and solids, at most {} are supported",
                                 config.file, config.links.size() + config.solids.size(),
                                 std::numeric_limits<std::uint16_t>::max() - 1));
  const double spacing = kBoundarySpacing * 2.0 * r;
  const sph::AnyKernel model_kernel = model.kernel;
  model.no_slip_scale =
      static_cast<float>(boundary::wall_friction_scale(model.kernel, 2.0 * r, spacing));
  std::vector<std::string> warnings = config.warnings;
  Solids solids = make_solids(config, model.kernel, r, warnings);
  if (const double dt = solids.carriage.max_time_step(); dt < model.min_time_step)
    warnings.push_back(fmt::format(
        "{}: <attach>: the links carry solid particles stably only at steps up to {:.3g} s, "
        "below min_time_step {:.3g} s: the run will be slow (a softer solid, a heavier link or "
        "a smaller region allow longer steps)",
        config.file, dt, model.min_time_step));
  boundary::BoundarySet boundary(
      boundary::StaticBoundary(config.static_collisions, 2.0 * r, spacing, model.kernel),
      boundary::MovingBoundary(config.links, 2.0 * r, spacing, model.kernel),
      solid_boundary(solids.solids, model.kernel, r));
  // The rigid side (engine and controllers' default gains) sees the links with the solid
  // particles they carry.
  scene::WorldConfig loaded;
  if (!solids.carriage.empty()) {
    loaded = config;
    loaded.links = solids.carriage.loaded_links();
  }
  const scene::WorldConfig &rigid_side = solids.carriage.empty() ? config : loaded;
  control::Controllers controllers(rigid_side);
  std::unique_ptr<rigid::RigidWorld> rigid = rigid::make_rigid_world(rigid_side);
  auto world = std::unique_ptr<World>(
      new World{config,
                std::move(boundary),
                make_simulation(config, std::move(model), std::move(particles)),
                {},
                std::move(rigid),
                std::move(controllers),
                {},
                removed_by_walls,
                removed_by_links,
                removed_by_solids,
                std::move(solids.solids),
                std::move(solids.carriage)});
  world->config.warnings = std::move(warnings);
  // ShapeDistance keeps a pointer to its shape: the world's own copy of the collisions.
  world->static_walls = boundary::WallContact(world->config.static_collisions, r);
  world->solid_walls = boundary::WallContact(world->config.static_collisions, world->config.links,
                                             std::move(solids.carriers), r);
  // Boundaries in place before the first step, for `info` and the first frame.
  if (world->rigid) {
    world->rigid->read_links(world->exchange.links);
    world->rigid->read_joints(world->exchange.joints);
  }
  world->boundary.update(world->exchange.links, world->fluid.particles().x, std::nullopt);
  world->boundary.place_solids(world->solids.x(), world->solids.v());
  world->flow = make_flow(
      config, model_kernel, r,
      escape_floor(config, world->boundary.view(), world->fluid.particles().x, r));
  return world;
}

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}

}  // namespace

double World::solids_time_step(double max_dt) const {
  const sph::FluidModel &model = fluid.model();
  // The solids' CFL condition, as the fluid's: no particle moves more than cfl 2 r in a step.
  const double speed = solids.max_speed();
  if (speed > 0.0) max_dt = std::min(max_dt, model.cfl * model.diameter() / speed);
  return std::min(solid_walls.approach_time_step(solids, max_dt), carriage.max_time_step());
}

const sph::StepStats &World::step(double max_dt) {
  if (!solids.empty() && rigid) {
    // The links where the last exchange left them, for the solids' approach to them.
    rigid->read_links(exchange.links);
    solid_walls.move(exchange.links);
  }
  const double solid_dt = solids_time_step(max_dt);
  const sph::TimeStepBound limit =
      solid_dt < max_dt ? sph::TimeStepBound::solids : sph::TimeStepBound::output;
  max_dt = solid_dt;
  if (!solids.empty()) {
    const auto start = Clock::now();
    boundary.place_solids(solids.x(), solids.v());
    exchange.boundary_seconds += seconds_since(start);
  }
  const coupling::RigidSide side{rigid.get(), &controllers};
  const sph::StepStats &stats =
      coupling::step_fluid(fluid, flow, boundary, side, exchange, max_dt, limit);
  if (!solids.empty()) step_solids(stats.dt);
  if (rigid) coupling::advance_rigid(side, stats.dt, exchange);
  if (!solids.empty() && rigid) {
    std::vector<rigid::LinkState> after;
    rigid->read_links(after);
    exchange.joint_wrenches =
        coupling::joint_wrenches(loaded_links(), config.gravity, stats.dt, exchange, after);
  }
  return stats;
}

void World::step_solids(double dt) {
  const auto start = Clock::now();
  // The fluid's impulse on each boundary particle of the solids, in the solids' order.
  const std::span<const std::uint32_t> order = boundary.solids().order();
  const std::vector<Vec3> &on_boundary = fluid.particle_impulses();
  fluid_impulse.assign(solids.size(), Vec3::Zero());
  for (std::size_t i = 0; i < order.size(); ++i) fluid_impulse[order[i]] = on_boundary[i];
  carriage.place(exchange.links, solids);
  // The links as the rigid engine has them (with the particles they carry), under their weight,
  // the fluid's wrench and what their joints did over the last step.
  solids.step(dt, config.gravity, fluid_impulse, solid_walls.walls(),
              solid_walls.movers(loaded_links(), config.gravity, exchange.wrenches,
                                 exchange.joint_wrenches, dt));
  carriage.add_reactions(solids, exchange.links, dt, exchange.wrenches);
  solid_walls.add_reactions(solids, dt, exchange.wrenches);
  solid_seconds += seconds_since(start);
  const double speed = solids.max_speed(), limit = fluid.model().speed_limit();
  if (!(speed <= limit))
    throw sph::DivergenceError(fluid.time(), "speed",
                               fmt::format("a solid particle moves at {:.4g} m/s, faster than the "
                                           "minimum time step can follow ({:.4g} m/s)",
                                           speed, limit));
}

}  // namespace hydrolink::driver

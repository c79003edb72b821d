#include "info.hpp"

#include "hydrolink/scene/sdf_element.hpp"
#include "hydrolink/sph/solvers/registry.hpp"

#include <fmt/format.h>
#include <fmt/ostream.h>

#include <variant>

namespace hydrolink::app {
namespace {

std::string describe(const scene::Shape &shape) {
  struct {
    std::string operator()(const scene::Box &b) const {
      return fmt::format("box {} x {} x {} m", b.size.x(), b.size.y(), b.size.z());
    }
    std::string operator()(const scene::Sphere &s) const {
      return fmt::format("sphere r {} m", s.radius);
    }
    std::string operator()(const scene::Cylinder &c) const {
      return fmt::format("cylinder r {} m, length {} m", c.radius, c.length);
    }
    std::string operator()(const scene::Capsule &c) const {
      return fmt::format("capsule r {} m, length {} m", c.radius, c.length);
    }
    std::string operator()(const scene::Ellipsoid &e) const {
      return fmt::format("ellipsoid radii {} {} {} m", e.radii.x(), e.radii.y(), e.radii.z());
    }
    std::string operator()(const scene::Mesh &m) const {
      return fmt::format("mesh {} (scale {} {} {}, {} triangles)", m.file, m.scale.x(), m.scale.y(),
                         m.scale.z(), m.surface->triangles.size());
    }
    std::string operator()(const scene::Plane &p) const {
      return fmt::format("plane, normal {} {} {} (infinite; sampled where the fluid reaches)",
                         p.normal.x(), p.normal.y(), p.normal.z());
    }
  } visitor;
  return std::visit(visitor, shape);
}

// Each emitter as built: where it points, what it puts out and when.
void print_emitters(std::ostream &out, const driver::World &world) {
  const scene::WorldConfig &c = world.config;
  std::size_t k = 0;
  for (const scene::FluidPhase &f : c.fluids)
    for (const scene::Emitter &e : f.emitters) {
      const sph::EmitterModel &m = world.flow.emitters()[k++].model;
      const auto t = e.pose.translation();
      // Rounded, so that a pose given in radians to 9 digits reads as the axis it means.
      const Vec3 axis = (e.pose.linear().col(2) * 1e6).array().round() / 1e6 + 0.0;
      const std::string opening =
          e.opening == scene::Emitter::Opening::box
              ? fmt::format("box {} x {} m", e.size.x(), e.size.y())
              : fmt::format("circle {} m", e.size.x());
      fmt::print(out,
                 "  emitter of '{}': {} at ({:.4g}, {:.4g}, {:.4g}) along ({:.3g}, {:.3g}, {:.3g}) "
                 "in the frame of {}; {} particles a layer every {:.4g} m at {} m/s: {:.4g} kg/s "
                 "from {} s to {} s\n",
                 f.name, opening, t.x(), t.y(), t.z(), axis.x(), axis.y(), axis.z(),
                 e.link.empty() ? "the world" : "link " + e.link, m.points.size(),
                 m.layer_spacing, e.speed, m.rest_density * m.area * m.speed, e.start_time,
                 e.end_time);
    }
}

void print_moving_models(std::ostream &out, const driver::World &world) {
  const scene::WorldConfig &c = world.config;
  fmt::print(out,
             "moving links            {} ({} fluid lattice points they overlapped removed; "
             "rigid step {} s)\n",
             c.links.size(), world.removed_by_links, c.rigid_step);
  std::string model;
  for (std::size_t k = 0; k < c.links.size(); ++k) {
    const scene::Link &l = c.links[k];
    if (l.model != model) fmt::print(out, "  model '{}'\n", model = l.model);
    const auto t = l.pose.translation();
    fmt::print(out,
               "    link '{}': mass {} kg, at ({:.4g}, {:.4g}, {:.4g}), {} collision(s), {} "
               "boundary particles\n",
               l.name, l.mass, t.x(), t.y(), t.z(), l.collisions.size(),
               world.boundary.links().count_of(k));
    for (const scene::Collision &col : l.collisions)
      fmt::print(out, "      {}: {}\n", col.name, describe(col.shape));
  }
  fmt::print(out, "joints                  {}\n", c.joints.size());
  for (const scene::Joint &j : c.joints) {
    fmt::print(out, "  {}::{}: {}, parent '{}', child '{}'", j.model, j.name, j.type, j.parent,
               j.child);
    if (j.dofs == 1)
      fmt::print(out, ", limits [{:.4g}, {:.4g}], effort <= {:.4g}", j.axes[0].lower,
                 j.axes[0].upper, j.axes[0].effort);
    fmt::print(out, "\n");
  }
  fmt::print(out, "controllers             {}\n", c.controllers.size());
  for (std::size_t k = 0; k < c.controllers.size(); ++k) {
    const scene::ModelPlugin &p = c.controllers[k];
    fmt::print(out, "  model '{}': {} ({})\n", p.model, p.name, p.element->where());
    if (const std::string derived = world.controllers.describe(k); !derived.empty())
      fmt::print(out, "    {}\n", derived);
  }
}

void print_solids(std::ostream &out, const driver::World &world) {
  if (world.solids.empty()) return;
  fmt::print(out, "solids                  {} ({} fluid lattice points they overlapped removed)\n",
             world.solids.bodies().size(), world.removed_by_solids);
  for (const sph::ElasticSolids::Body &b : world.solids.bodies()) {
    std::size_t held = 0;
    for (std::size_t i = b.first; i < b.first + b.count; ++i) held += world.solids.held()[i];
    fmt::print(out,
               "  solid '{}': {} particles ({} held), density {} kg/m^3, E {} Pa, nu {}, "
               "damping {} 1/s, grid damping {}, step dissipation {}, zero-energy stiffness {}, "
               "solver tolerance {}, friction {}, creep speed {} m/s\n",
               b.name, b.count, held, b.density, b.young_modulus, b.poisson_ratio, b.damping,
               b.grid_damping, b.step_dissipation, b.zero_energy_stiffness, b.tolerance, b.friction,
               b.creep_speed);
  }
  if (!world.carriage.empty())
    fmt::print(out,
               "  {} held particles carried by links; the links take their reaction stably at "
               "time steps up to {:.3g} s\n",
               world.carriage.size(), world.carriage.max_time_step());
}

}  // namespace

void print_info(std::ostream &out, const driver::World &world) {
  const scene::WorldConfig &c = world.config;
  const sph::FluidModel &m = world.fluid.model();
  fmt::print(out, "world '{}' ({})\n", c.name, c.file);
  fmt::print(out, "gravity                 {} {} {} m/s^2\n", c.gravity.x(), c.gravity.y(),
             c.gravity.z());
  fmt::print(out,
             "fluid particles         {} ({} lattice points inside static collisions removed)\n",
             world.fluid.particles().size(), world.removed_by_walls);
  fmt::print(out, "boundary particles      {} (spacing {:.4g} m, {:.4g} m below the surfaces)\n",
             world.boundary.size(), world.boundary.walls().spacing(),
             world.boundary.walls().offset());
  fmt::print(out, "parameters (solver {}: {})\n", m.solver,
             sph::pressure_solver(m.solver).doc);
  for (const Parameter &p : sph::parameters_used(m.solver)) {
    const std::string value = p.kind == Parameter::Kind::choice
                                  ? c.parameters.choice(p)
                                  : format_number(c.parameters.number(p));
    fmt::print(out, "  {:<25}{}{}{}{}\n", p.name, value, p.unit.empty() ? "" : " ",
               p.unit, c.parameters.given(p) ? "" : " (default)");
  }
  if (const std::string derived = world.fluid.solver().describe(); !derived.empty())
    fmt::print(out, "  {}: {}\n", m.solver, derived);
  fmt::print(out, "  kernel support        {} m\n", m.support());
  std::string forces;
  for (const auto &f : world.fluid.forces()) forces += (forces.empty() ? "" : ", ") + std::string(f->name());
  fmt::print(out, "  forces                {}\n", forces.empty() ? "none" : forces);
  for (const auto &f : world.fluid.forces())
    if (const std::string derived = f->describe(); !derived.empty())
      fmt::print(out, "  {}: {}\n", f->name(), derived);
  fmt::print(out, "  end_time              {} s\n", c.end_time);
  fmt::print(out, "  output rate           {} frames/s\n", c.output.rate);
  for (const scene::FluidPhase &f : c.fluids) {
    fmt::print(out,
               "fluid '{}'              density {} kg/m^3, viscosity {} m^2/s (at walls {}), {} "
               "block(s), {} shape(s), {} emitter(s), {} sink(s)\n",
               f.name, f.density(), f.viscosity(), f.boundary_viscosity(), f.blocks.size(),
               f.shapes.size(), f.emitters.size(), f.sinks.size());
    for (const scene::Sink &s : f.sinks) {
      const auto t = s.pose.translation();
      fmt::print(out, "  sink: box {} x {} x {} m at ({:.4g}, {:.4g}, {:.4g})\n", s.size.x(),
                 s.size.y(), s.size.z(), t.x(), t.y(), t.z());
    }
  }
  print_emitters(out, world);
  print_solids(out, world);
  fmt::print(out, "static collisions       {}\n", c.static_collisions.size());
  for (std::size_t k = 0; k < c.static_collisions.size(); ++k) {
    const scene::Collision &col = c.static_collisions[k];
    const auto t = col.pose.translation();
    fmt::print(out, "  {}::{}::{}: {} at ({:.4g}, {:.4g}, {:.4g}), {} boundary particles\n",
               col.model, col.link, col.name, describe(col.shape), t.x(), t.y(), t.z(),
               world.boundary.walls().count_of(k));
  }
  print_moving_models(out, world);
  for (const std::string &w : c.warnings) fmt::print(out, "warning: {}\n", w);
}

}  // namespace hydrolink::app

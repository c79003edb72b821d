#include "hydrolink/io/frame_writer.hpp"

#include "hydrolink/boundary/shape_mesh.hpp"
#include "hydrolink/io/atomic_file.hpp"
#include "hydrolink/io/bgeo.hpp"
#include "hydrolink/io/vtk.hpp"

#include <fmt/format.h>

#include <algorithm>

namespace hydrolink::io {
namespace {

std::filesystem::path prepared(const std::filesystem::path &out) {
  create_output_directories(out / "fluid");
  create_output_directories(out / "bodies");
  return out;
}

// Triangles a few per particle diameter: enough to see the shapes, small next to the fluid.
scene::TriangleMesh surface_of(const scene::Shape &shape, const scene::WorldConfig &config) {
  const double edge = 4.0 * config.particle_radius();
  if (const auto *plane = std::get_if<scene::Plane>(&shape)) {
    // Planes are infinite: drawn as a square reaching well past the fluid.
    double reach = 0.0;
    for (const scene::FluidPhase &f : config.fluids)
      for (const scene::Block &b : f.blocks)
        reach = std::max({reach, b.min.cwiseAbs().maxCoeff(), b.max.cwiseAbs().maxCoeff()});
    return boundary::triangulate_plane(*plane, 2.0 * reach);
  }
  return boundary::triangulate(shape, edge);
}

}  // namespace

FrameWriter::FrameWriter(const std::filesystem::path &out, const scene::WorldConfig &config)
    : out_(prepared(out)),
      index_(out_ / "frames.csv"),
      fluid_series_(out_ / "fluid.vtk.series"),
      bodies_series_(out_ / "bodies.vtk.series"),
      vtk_(config.output.vtk),
      bgeo_(config.output.bgeo),
      particle_radius_(config.particle_radius()),
      links_(config.links),
      joints_config_(config.joints),
      impulse_(config.links.size()) {
  if (!links_.empty()) bodies_.emplace(out_ / "bodies.csv");
  if (!links_.empty() && std::any_of(joints_config_.begin(), joints_config_.end(),
                                     [](const scene::Joint &j) { return j.dofs == 1; }))
    joints_.emplace(out_ / "joints.csv");
  for (const scene::Collision &c : config.static_collisions)
    surfaces_.push_back({surface_of(c.shape, config), c.pose, -1});
  for (std::size_t k = 0; k < config.links.size(); ++k)
    for (const scene::Collision &c : config.links[k].collisions)
      surfaces_.push_back({surface_of(c.shape, config), c.pose, static_cast<int>(k)});
}

std::string FrameWriter::write_surfaces(int frame, const Snapshot &snapshot) {
  if (surfaces_.empty()) return "";
  std::vector<io::SurfacePart> parts;
  for (const Surface &s : surfaces_) {
    const scene::Pose pose = s.link < 0 ? s.pose : snapshot.links[s.link].pose * s.pose;
    parts.push_back({&s.mesh, pose, s.link + 1});
  }
  const std::string file = fmt::format("bodies/bodies_{:06d}.vtk", frame);
  io::write_bodies_vtk(out_ / file, parts, snapshot.time);
  bodies_series_.add(file, snapshot.time);
  return file;
}

void FrameWriter::add_exchange(std::span<const rigid::Wrench> wrenches, double dt) {
  for (std::size_t k = 0; k < impulse_.size(); ++k) {
    impulse_[k].force += dt * wrenches[k].force;
    impulse_[k].torque += dt * wrenches[k].torque;
  }
  interval_ += dt;
}

void FrameWriter::write(const Snapshot &snapshot, int frame) {
  const double time = snapshot.time;
  io::FrameFiles files;
  if (vtk_) {
    files.vtk = fmt::format("fluid/fluid_{:06d}.vtk", frame);
    io::write_fluid_vtk(out_ / files.vtk, snapshot.particles, time, particle_radius_);
    fluid_series_.add(files.vtk, time);
  }
  if (bgeo_) {
    files.bgeo = fmt::format("fluid/fluid_{:06d}.bgeo", frame);
    io::write_fluid_bgeo(out_ / files.bgeo, snapshot.particles, time);
  }
  files.bodies = write_surfaces(frame, snapshot);
  index_.add(frame, time, files, snapshot);
  if (bodies_) {
    std::vector<rigid::Wrench> mean(impulse_.size());
    if (interval_ > 0.0)
      for (std::size_t k = 0; k < mean.size(); ++k)
        mean[k] = {impulse_[k].force / interval_, impulse_[k].torque / interval_};
    bodies_->add(time, links_, snapshot.links, mean);
  }
  if (joints_) joints_->add(time, joints_config_, snapshot.joints, snapshot.commands);
  impulse_.assign(impulse_.size(), {});
  interval_ = 0.0;
}

}  // namespace hydrolink::io

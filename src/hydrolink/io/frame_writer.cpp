#include "hydrolink/io/frame_writer.hpp"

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
      impulse_(config.links.size()),
      surfaces_(config) {
  if (!links_.empty()) bodies_.emplace(out_ / "bodies.csv");
  if (!links_.empty() && std::any_of(joints_config_.begin(), joints_config_.end(),
                                     [](const scene::Joint &j) { return j.dofs == 1; }))
    joints_.emplace(out_ / "joints.csv");
}

std::string FrameWriter::write_surfaces(int frame, const Snapshot &snapshot) {
  if (surfaces_.empty()) return "";
  const std::string file = fmt::format("bodies/bodies_{:06d}.vtk", frame);
  io::write_bodies_vtk(out_ / file, surfaces_.place(snapshot.links, snapshot.time));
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

#include "hydrolink/driver/frame_writer.hpp"

#include "hydrolink/io/vtk.hpp"

#include <fmt/format.h>

namespace hydrolink::driver {
namespace {

std::filesystem::path prepared(const std::filesystem::path &out) {
  std::filesystem::create_directories(out / "fluid");
  return out;
}

}  // namespace

FrameWriter::FrameWriter(const std::filesystem::path &out, const World &world)
    : out_(prepared(out)), index_(out_ / "frames.csv"), impulse_(world.config.links.size()) {
  if (world.rigid) bodies_.emplace(out_ / "bodies.csv");
}

void FrameWriter::add_exchange(const World &world, double dt) {
  for (std::size_t k = 0; k < impulse_.size(); ++k) {
    impulse_[k].force += dt * world.exchange.wrenches[k].force;
    impulse_[k].torque += dt * world.exchange.wrenches[k].torque;
  }
  interval_ += dt;
}

void FrameWriter::write(const World &world, int frame) {
  const double time = world.fluid.time();
  const std::string file = fmt::format("fluid/fluid_{:06d}.vtk", frame);
  io::write_fluid_vtk(out_ / file, world.fluid.particles(), time);
  index_.add(frame, time, file);
  if (bodies_) {
    world.rigid->read_links(states_);
    std::vector<rigid::Wrench> mean(impulse_.size());
    if (interval_ > 0.0)
      for (std::size_t k = 0; k < mean.size(); ++k)
        mean[k] = {impulse_[k].force / interval_, impulse_[k].torque / interval_};
    bodies_->add(time, world.config.links, states_, mean);
  }
  impulse_.assign(impulse_.size(), {});
  interval_ = 0.0;
}

}  // namespace hydrolink::driver

#include "hydrolink/rigid/gz/gz_world.hpp"

#include "hydrolink/scene/input_error.hpp"

#include <fmt/format.h>
#include <ignition/physics/FeatureList.hh>
#include <ignition/physics/ForwardStep.hh>
#include <ignition/physics/FrameSemantics.hh>
#include <ignition/physics/GetEntities.hh>
#include <ignition/physics/Link.hh>
#include <ignition/physics/RequestEngine.hh>
#include <ignition/physics/config.hh>
#include <ignition/physics/sdf/ConstructWorld.hh>
#include <ignition/plugin/Loader.hh>
#include <sdf/Root.hh>
#include <sdf/World.hh>

#include <chrono>
#include <cmath>

namespace hydrolink::rigid {
namespace {

namespace gzp = ignition::physics;

using Features =
    gzp::FeatureList<gzp::sdf::ConstructSdfWorld, gzp::ForwardStep, gzp::GetModelFromWorld,
                     gzp::GetLinkFromModel, gzp::LinkFrameSemantics,
                     gzp::AddLinkExternalForceTorque>;
using Engine = gzp::Engine3dPtr<Features>;
using World = gzp::World3dPtr<Features>;
using Link = gzp::Link3dPtr<Features>;

constexpr const char *kPluginFile = "libignition-physics5-dartsim-plugin.so";
constexpr const char *kPluginName = "ignition::physics::dartsim::Plugin";

class GzWorld final : public RigidWorld {
 public:
  explicit GzWorld(const scene::WorldConfig &config) : step_(config.rigid_step) {
    load_engine(config.file);
    load_world(config);
  }

  void read_links(std::vector<LinkState> &out) const override {
    out.resize(links_.size());
    for (std::size_t k = 0; k < links_.size(); ++k) {
      const gzp::FrameData3d f = links_[k]->FrameDataRelativeToWorld();
      LinkState &s = out[k];
      s.pose = f.pose;
      s.center_of_mass = f.pose * com_[k];
      s.angular_velocity = f.angularVelocity;
      s.linear_velocity =
          f.linearVelocity + f.angularVelocity.cross(s.center_of_mass - f.pose.translation());
    }
  }

  void advance(double dt, std::span<const Wrench> wrenches) override {
    const int steps = std::max(1, static_cast<int>(std::ceil(dt / step_ - 1e-9)));
    const double h = dt / steps;
    gzp::ForwardStep::Input input;
    gzp::ForwardStep::State state;
    gzp::ForwardStep::Output output;
    input.Get<std::chrono::steady_clock::duration>() =
        std::chrono::duration_cast<std::chrono::steady_clock::duration>(
            std::chrono::duration<double>(h));
    for (int s = 0; s < steps; ++s) {
      for (std::size_t k = 0; k < links_.size(); ++k) {
        links_[k]->AddExternalForce(wrenches[k].force, gzp::FrameID::World(), com_[k]);
        links_[k]->AddExternalTorque(wrenches[k].torque, gzp::FrameID::World());
      }
      world_->Step(output, state, input);
    }
    time_ += dt;
  }

  double time() const override { return time_; }

 private:
  void load_engine(const std::string &file) {
    const std::string path = std::string(IGNITION_PHYSICS_ENGINE_INSTALL_DIR) + "/" + kPluginFile;
    if (loader_.LoadLib(path).count(kPluginName) == 0)
      throw scene::InputError(fmt::format(
          "{}: cannot load the rigid-body engine {} from {} (package "
          "libignition-physics5-dartsim-plugin5)",
          file, kPluginName, path));
    engine_ = gzp::RequestEngine3d<Features>::From(loader_.Instantiate(kPluginName));
    if (!engine_)
      throw scene::InputError(
          fmt::format("{}: the dartsim plugin lacks a feature hydrolink needs", file));
  }

  void load_world(const scene::WorldConfig &config) {
    const sdf::Errors errors = root_.Load(config.file);
    if (!errors.empty() || root_.WorldCount() != 1)
      throw scene::InputError(config.file + ": the rigid-body engine could not load the world");
    world_ = engine_->ConstructWorld(*root_.WorldByIndex(0));
    if (!world_) throw scene::InputError(config.file + ": dartsim could not build the world");
    for (const scene::Link &l : config.links) {
      auto model = world_->GetModel(l.model);
      Link link = model ? model->GetLink(l.name) : nullptr;
      if (!link)
        throw scene::InputError(fmt::format("{}: dartsim did not build link '{}' of model '{}'",
                                            l.location, l.name, l.model));
      links_.push_back(link);
      com_.push_back(l.center_of_mass);
    }
  }

  double step_;
  double time_ = 0.0;
  ignition::plugin::Loader loader_;
  sdf::Root root_;
  Engine engine_;
  World world_;
  std::vector<Link> links_;
  std::vector<Vec3> com_;
};

}  // namespace

std::unique_ptr<RigidWorld> make_gz_world(const scene::WorldConfig &config) {
  return std::make_unique<GzWorld>(config);
}

}  // namespace hydrolink::rigid

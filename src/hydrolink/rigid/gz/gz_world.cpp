#include "hydrolink/rigid/gz/gz_world.hpp"

#include "hydrolink/input_error.hpp"
#include "hydrolink/rigid/gz/compiled_sdf.hpp"

#include <fmt/format.h>
#include <dart/dynamics/BodyNode.hpp>
#include <dart/dynamics/ShapeNode.hpp>
#include <dart/dynamics/Skeleton.hpp>
#include <ignition/common/Console.hh>
#include <ignition/common/Mesh.hh>
#include <ignition/common/SubMesh.hh>
#include <ignition/physics/FeatureList.hh>
#include <ignition/physics/ForwardStep.hh>
#include <ignition/physics/FrameSemantics.hh>
#include <ignition/physics/GetEntities.hh>
#include <ignition/physics/Joint.hh>
#include <ignition/physics/Link.hh>
#include <ignition/physics/RequestEngine.hh>
#include <ignition/physics/Shape.hh>
#include <ignition/physics/config.hh>
#include <ignition/physics/dartsim/World.hh>
#include <ignition/physics/mesh/MeshShape.hh>
#include <ignition/physics/sdf/ConstructWorld.hh>
#include <ignition/plugin/Loader.hh>
#include <sdf/Root.hh>
#include <sdf/World.hh>

#include <chrono>
#include <cmath>
#include <cstdint>
#include <stdexcept>

namespace hydrolink::rigid {
namespace {

namespace gzp = ignition::physics;

using Features =
    gzp::FeatureList<gzp::sdf::ConstructSdfWorld, gzp::ForwardStep, gzp::GetModelFromWorld,
                     gzp::GetLinkFromModel, gzp::GetJointFromModel, gzp::LinkFrameSemantics,
                     gzp::AddLinkExternalForceTorque, gzp::GetBasicJointState,
                     gzp::SetBasicJointState, gzp::mesh::AttachMeshShapeFeature,
                     gzp::CollisionFilterMaskFeature, gzp::dartsim::RetrieveWorld>;
using Engine = gzp::Engine3dPtr<Features>;
using World = gzp::World3dPtr<Features>;
using Link = gzp::Link3dPtr<Features>;
using Joint = gzp::Joint3dPtr<Features>;

constexpr const char *kPluginFile = "libignition-physics5-dartsim-plugin.so";
constexpr const char *kPluginName = "ignition::physics::dartsim::Plugin";

// The surface the fluid also sees (scaled, welded, facing outward) as the mesh DART collides
// with, at scale 1: DART refuses a negative scale (an assertion), and its mesh shape reads a
// normal for every vertex (meshes without them, such as OBJ files without `vn`, crash it).
std::unique_ptr<ignition::common::Mesh> dart_mesh(const scene::TriangleMesh &surface) {
  ignition::common::SubMesh sub;
  for (const Vec3 &v : surface.vertices) {
    sub.AddVertex(v.x(), v.y(), v.z());
    sub.AddNormal(0, 0, 0);
  }
  for (const auto &t : surface.triangles)
    for (std::uint32_t i : t) sub.AddIndex(i);
  sub.RecalculateNormals();
  auto out = std::make_unique<ignition::common::Mesh>();
  out->AddSubMesh(sub);
  return out;
}

class GzWorld final : public RigidWorld {
 public:
  explicit GzWorld(const scene::WorldConfig &config) : step_(config.rigid_step) {
    load_engine(config.file);
    build_world(config);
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

  void read_joints(std::vector<JointState> &out) const override {
    out.assign(joints_.size(), {});
    for (std::size_t j = 0; j < joints_.size(); ++j)
      if (joints_[j]) out[j] = {joints_[j]->GetPosition(0), joints_[j]->GetVelocity(0)};
  }

  void step(double h, std::span<const Wrench> wrenches, std::span<const double> efforts) override {
    for (std::size_t k = 0; k < links_.size(); ++k) {
      links_[k]->AddExternalForce(wrenches[k].force, gzp::FrameID::World(), com_[k]);
      links_[k]->AddExternalTorque(wrenches[k].torque, gzp::FrameID::World());
    }
    for (std::size_t j = 0; j < efforts.size(); ++j)
      if (joints_[j]) joints_[j]->SetForce(0, efforts[j]);
    gzp::ForwardStep::Input input;
    gzp::ForwardStep::State state;
    gzp::ForwardStep::Output output;
    input.Get<std::chrono::steady_clock::duration>() =
        std::chrono::duration_cast<std::chrono::steady_clock::duration>(
            std::chrono::duration<double>(h));
    world_->Step(output, state, input);
    time_ += h;
  }

  double max_step() const override { return step_; }
  double time() const override { return time_; }

  // DART's state between steps: every skeleton's generalised positions and velocities (the
  // accelerations, forces and commands a step leaves are cleared or recomputed by the next),
  // and the clocks. Positions are DART's own coordinates, so they go back without the round
  // trip through poses that gz-physics's setters would take.
  std::vector<double> save_state() const override {
    const dart::simulation::WorldPtr dart = world_->GetDartsimWorld();
    std::vector<double> out{time_, dart->getTime()};
    for (std::size_t k = 0; k < dart->getNumSkeletons(); ++k) {
      const dart::dynamics::SkeletonPtr skeleton = dart->getSkeleton(k);
      for (std::size_t i = 0; i < skeleton->getNumDofs(); ++i)
        out.insert(out.end(), {skeleton->getPosition(i), skeleton->getVelocity(i)});
    }
    return out;
  }

  void restore_state(std::span<const double> state) override {
    const dart::simulation::WorldPtr dart = world_->GetDartsimWorld();
    std::size_t size = 2;
    for (std::size_t k = 0; k < dart->getNumSkeletons(); ++k)
      size += 2 * dart->getSkeleton(k)->getNumDofs();
    if (state.size() != size)
      throw std::invalid_argument(fmt::format(
          "the rigid-body state has {} numbers where this world has {}", state.size(), size));
    time_ = state[0];
    dart->setTime(state[1]);
    const double *next = state.data() + 2;
    for (std::size_t k = 0; k < dart->getNumSkeletons(); ++k) {
      const dart::dynamics::SkeletonPtr skeleton = dart->getSkeleton(k);
      for (std::size_t i = 0; i < skeleton->getNumDofs(); ++i, next += 2) {
        skeleton->setPosition(i, next[0]);
        skeleton->setVelocity(i, next[1]);
      }
    }
  }

 private:
  void load_engine(const std::string &file) {
    const std::string path = std::string(IGNITION_PHYSICS_ENGINE_INSTALL_DIR) + "/" + kPluginFile;
    if (loader_.LoadLib(path).count(kPluginName) == 0)
      throw InputError(
          fmt::format("{}: cannot load the rigid-body engine {} from {} (package "
                      "libignition-physics5-dartsim-plugin5)",
                      file, kPluginName, path));
    engine_ = gzp::RequestEngine3d<Features>::From(loader_.Instantiate(kPluginName));
    if (!engine_)
      throw InputError(fmt::format("{}: the dartsim plugin lacks a feature hydrolink needs", file));
  }

  void build_world(const scene::WorldConfig &config) {
    const sdf::Errors errors = root_.LoadSdfString(gz::compiled_sdf(config));
    if (!errors.empty() || root_.WorldCount() != 1)
      throw InputError(
          fmt::format("{}: the rigid-body engine could not read the compiled world: {}",
                      config.file, errors.empty() ? "no world" : errors.front().Message()));
    {
      // dartsim logs an error for every mesh collision it skips; they are attached below.
      const int verbosity = ignition::common::Console::Verbosity();
      ignition::common::Console::SetVerbosity(0);
      world_ = engine_->ConstructWorld(*root_.WorldByIndex(0));
      ignition::common::Console::SetVerbosity(verbosity);
    }
    if (!world_) throw InputError(config.file + ": dartsim could not build the world");
    for (std::size_t k = 0; k < config.links.size(); ++k) {
      const scene::Link &l = config.links[k];
      Link link = find_link(model_of(config, l.model), gz::link_name(k), l.location);
      links_.push_back(link);
      com_.push_back(l.center_of_mass);
      for (const scene::Collision &c : l.collisions)
        attach_mesh(link, model_of(config, l.model), gz::link_name(k), c);
    }
    for (std::size_t k = 0; k < config.joints.size(); ++k) {
      const scene::Joint &j = config.joints[k];
      Joint joint = j.dofs == 1
                        ? world_->GetModel(model_of(config, j.model))->GetJoint(gz::joint_name(k))
                        : nullptr;
      if (j.dofs == 1 && !joint)
        throw InputError(fmt::format("{}: dartsim did not build joint '{}' of model '{}'",
                                     j.location, j.name, j.model));
      joints_.push_back(joint);
    }
    const Link ground = find_link(gz::kStaticModel, gz::kStaticLink, config.file);
    for (const scene::Collision &c : config.static_collisions)
      attach_mesh(ground, gz::kStaticModel, gz::kStaticLink, c);
  }

  static std::string model_of(const scene::WorldConfig &config, const std::string &name) {
    for (std::size_t m = 0; m < config.models.size(); ++m)
      if (config.models[m].name == name) return gz::model_name(m);
    throw std::logic_error("a link or joint of model '" + name + "', which the config lacks");
  }

  Link find_link(const std::string &model, const std::string &name, const std::string &where) {
    auto m = world_->GetModel(model);
    Link link = m ? m->GetLink(name) : nullptr;
    if (!link)
      throw InputError(
          fmt::format("{}: dartsim did not build link {} of model {}", where, name, model));
    return link;
  }

  // dartsim builds every collision from SDF but meshes; those are attached here, to link `name`
  // of model `model`, with their <surface> set as dartsim sets it for the others.
  void attach_mesh(const Link &link, const std::string &model, const std::string &name,
                   const scene::Collision &c) {
    const auto *mesh = std::get_if<scene::Mesh>(&c.shape);
    if (!mesh) return;
    meshes_.push_back(dart_mesh(*mesh->surface));
    auto shape = link->AttachMeshShape(c.name, *meshes_.back(), c.pose, Eigen::Vector3d::Ones());
    if (!shape)
      throw InputError(fmt::format("{}: dartsim could not attach mesh {}", c.location, mesh->file));
    shape->SetCollisionFilterMask(static_cast<std::uint16_t>(c.surface.collide_bitmask));
    dart::dynamics::BodyNode *body =
        world_->GetDartsimWorld()->getSkeleton(model)->getBodyNode(name);
    set_surface(*body->getShapeNode(body->getNumShapeNodes() - 1), c.surface);
  }

  static void set_surface(dart::dynamics::ShapeNode &node, const scene::Surface &s) {
    auto *aspect = node.getDynamicsAspect(true);  // dartsim may attach meshes without one
    aspect->setPrimaryFrictionCoeff(s.mu);
    aspect->setSecondaryFrictionCoeff(s.mu2);
    aspect->setPrimarySlipCompliance(s.slip1);
    aspect->setSecondarySlipCompliance(s.slip2);
    aspect->setRestitutionCoeff(s.restitution);
    if (s.fdir1 != Vec3::Zero()) {
      aspect->setFirstFrictionDirection(s.fdir1);
      aspect->setFirstFrictionDirectionFrame(&node);
    }
  }

  double step_;
  double time_ = 0.0;
  ignition::plugin::Loader loader_;
  std::vector<std::unique_ptr<ignition::common::Mesh>> meshes_;  // outlive the world using them
  sdf::Root root_;
  Engine engine_;
  World world_;
  std::vector<Link> links_;
  std::vector<Vec3> com_;
  std::vector<Joint> joints_;  // null for joints without a degree of freedom
};

}  // namespace

std::unique_ptr<RigidWorld> make_gz_world(const scene::WorldConfig &config) {
  return std::make_unique<GzWorld>(config);
}

}  // namespace hydrolink::rigid

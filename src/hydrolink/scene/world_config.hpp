// Plain, read-only description of a world as read from its SDF file: the fluid plugin's
// parameters, the fluids, every static collision shape and the moving models with all a rigid
// engine needs to build them (rigid/factory.hpp). Built once by load_world(), never changed
// during a run; it holds no SDF objects, so nothing reads the file again.
#pragma once

#include "hydrolink/parameter.hpp"
#include "hydrolink/sph/elastic/solid_material.hpp"
#include "hydrolink/sph/material.hpp"
#include "hydrolink/sph/model.hpp"
#include "hydrolink/types.hpp"

#include <Eigen/Geometry>

#include <array>
#include <cstdint>
#include <limits>
#include <memory>
#include <string>
#include <variant>
#include <vector>

namespace hydrolink::scene {

using Pose = Eigen::Isometry3d;

// Shapes, in the collision's own frame, as SDF defines them.
struct Box {
  Vec3 size;  // full edge lengths, centred on the origin
};
struct Sphere {
  double radius;
};
struct Cylinder {
  double radius;
  double length;  // along local z, centred
};
struct Capsule {
  double radius;
  double length;  // of the cylindrical part, along local z, centred
};
struct Ellipsoid {
  Vec3 radii;
};
struct Plane {
  Vec3 normal;  // unit, in the collision frame; the plane passes through the origin
};
// A closed triangle surface; triangles are counter-clockwise seen from outside.
struct TriangleMesh {
  std::vector<Vec3> vertices;
  std::vector<std::array<std::uint32_t, 3>> triangles;
};
struct Mesh {
  std::string file;  // absolute path
  Vec3 scale = Vec3::Ones();
  std::shared_ptr<const TriangleMesh> surface;  // scaled, in the collision frame
};
using Shape = std::variant<Box, Sphere, Cylinder, Capsule, Ellipsoid, Plane, Mesh>;

// <surface> of a collision: how it touches other collisions in the rigid engine, with SDF's
// defaults. The fluid does not read it.
struct Surface {
  double mu = 1.0, mu2 = 1.0;  // Coulomb friction along the first and second directions
  Vec3 fdir1 = Vec3::Zero();   // first friction direction, collision frame; zero: the engine picks
  double slip1 = 0.0, slip2 = 0.0;    // force-dependent slip, m/(N s)
  double restitution = 0.0;           // <bounce><restitution_coefficient>
  unsigned collide_bitmask = 0xffff;  // collisions whose masks share no bit never touch
};

struct Collision {
  std::string model, link, name;
  // Collision frame in world coordinates (static collisions) or in its link's frame (links
  // of moving models).
  Pose pose = Pose::Identity();
  Shape shape;
  Surface surface{};
  std::string location{};  // "FILE:LINE" of the <collision>, for error messages
};

// A link of a non-static model: a rigid body the rigid engine moves and the fluid pushes.
struct Link {
  std::string model, name;             // model: scoped name (outer::inner) for nested models
  Pose pose = Pose::Identity();        // initial link frame in world coordinates
  double mass = 0.0;                   // kg
  Vec3 center_of_mass = Vec3::Zero();  // in the link frame
  // About the centre of mass, in the link frame's axes (SDF's <inertia> rotated out of the
  // inertial frame), kg m^2.
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();
  std::vector<Collision> collisions;  // poses relative to the link frame
  std::string location{};
};

// An <axis> or <axis2> of a joint, in the child link's frame. SDF's "no limit" reads as
// infinity.
struct JointAxis {
  Vec3 xyz = Vec3::UnitZ();                                 // unit
  double lower = -std::numeric_limits<double>::infinity();  // rad or m
  double upper = std::numeric_limits<double>::infinity();
  double effort = std::numeric_limits<double>::infinity();        // |effort| bound, N m or N
  double max_velocity = std::numeric_limits<double>::infinity();  // rad/s or m/s
  // <dynamics>
  double damping = 0.0;                                   // N m s/rad or N s/m
  double friction = 0.0;                                  // N m or N
  double spring_reference = 0.0, spring_stiffness = 0.0;  // rad or m, N m/rad or N/m
};

struct Joint {
  std::string model, name, type, parent, child;  // parent "world": the joint holds the child
  // Revolute, continuous and prismatic joints have one degree of freedom a controller can drive;
  // other types have 0 here.
  int dofs = 0;
  // One per axis the type has: revolute, continuous, prismatic and screw 1 (a continuous joint
  // has no position limits), universal 2, fixed and ball none. load_world refuses gearbox and
  // revolute2 joints, which DART cannot build.
  std::vector<JointAxis> axes{};
  double thread_pitch = 0.0;              // of a screw joint, <thread_pitch>
  Pose pose_in_child = Pose::Identity();  // the joint frame, in the child link's frame
  std::string location{};

  // The |effort| bound a controller's command is clamped to.
  double effort_limit() const {
    return dofs == 1 ? axes[0].effort : std::numeric_limits<double>::infinity();
  }
};

// A non-static model: its links and joints carry its name.
struct Model {
  std::string name;
  bool self_collide = false;  // <self_collide>: its links collide with each other
};

class PluginElement;
// A <plugin> inside a non-static model (sdformat puts one given in the model's <include> there
// too) whose name starts with "hydrolink::": a controller of the model's joints, built by
// control/controllers.cpp from the element.
struct ModelPlugin {
  std::string model;
  std::string name;  // the name attribute, e.g. hydrolink::TravellingWave
  std::shared_ptr<const PluginElement> element;
};

struct Block {
  Vec3 min, max;
  Vec3 velocity = Vec3::Zero();  // initial, m/s
  std::string location{};        // "FILE:LINE" of the <block>, for error messages
};

// A <shape> of a fluid: the points of the block lattice over its world-aligned bounding box that
// lie inside the geometry.
struct FluidShape {
  Pose pose = Pose::Identity();  // world frame
  Shape shape;                   // any but a plane
  Block bounds;                  // world-aligned box around it, with the velocity and location
};

// An <emitter> of a fluid (sph/emitter.hpp, scene/fluid_flow.hpp): an opening that pushes the
// fluid out along its +z, fixed in the world or carried by a link (a nozzle).
struct Emitter {
  enum class Opening { circle, box };
  Pose pose = Pose::Identity();  // in the link's frame, or the world's
  Opening opening = Opening::circle;
  Eigen::Vector2d size = Eigen::Vector2d::Zero();  // circle: diameter, 0; box: width, height (m)
  double speed = 0.0;                              // m/s
  double start_time = 0.0, end_time = 1e9;         // s
  std::string link{};   // scoped "model::link"; empty: the world
  int link_index = -1;  // into WorldConfig::links; -1: the world
  std::string location{}, link_location{};  // "FILE:LINE" of the <emitter>, of its <link>
};

// A <sink> of a fluid: a box that removes the fluid's particles that enter it.
struct Sink {
  Pose pose = Pose::Identity();  // of the box's centre, world
  Vec3 size = Vec3::Zero();      // edge lengths, m
  std::string location{};
};

struct FluidPhase {
  std::string name;
  ParameterValues material;  // for sph/material.hpp's table
  std::vector<Block> blocks;
  std::vector<FluidShape> shapes;
  std::vector<Emitter> emitters;
  std::vector<Sink> sinks;

  double density() const { return material.number(sph::kRestDensity); }           // kg/m^3
  double viscosity() const { return material.number(sph::kKinematicViscosity); }  // m^2/s
  double boundary_viscosity() const { return material.number(sph::kBoundaryViscosity); }
  double surface_tension() const { return material.number(sph::kSurfaceTension); }  // N/m
  double vorticity() const { return material.number(sph::kVorticity); }  // m^2/s
};

// An <attach> of a solid: its particles inside the region are carried rigidly by a moving link,
// or held in the world (a clamp).
struct SolidAttachment {
  Pose pose = Pose::Identity();  // in the link's frame at its initial pose, or the world's
  Shape shape;                   // any but a plane
  std::string location{};
  std::string link{};           // scoped "model::link"; empty: the world
  int link_index = -1;          // into WorldConfig::links; -1: the world
  std::string link_location{};  // "FILE:LINE" of the <link>
};

// A <solid> of the plugin (sph/elastic/): an elastic body filled on the fluid's lattice.
struct SolidConfig {
  std::string name;
  ParameterValues material;  // for sph::kSolidParameters
  std::vector<FluidShape> shapes;
  std::vector<SolidAttachment> attachments;
  std::string location{};
};

// <air> of the plugin (sph/air.hpp): absent, no air drag.
struct AirConfig {
  bool present = false;
  ParameterValues values;  // for sph::kAirParameters
  Vec3 velocity = Vec3::Zero();  // <velocity>, the wind, m/s
};

struct OutputConfig {
  double rate = 25.0;             // frames per simulated second
  bool vtk = true, bgeo = false;  // fluid frame formats, <format>
};

struct TransportConfig {
  double rate = 0.0;  // publications per wall-clock second; 0: off
};

struct WorldConfig {
  std::string file;  // absolute path of the SDF file
  // fnv1a of its bytes as loaded: a checkpoint carries it, so that --resume refuses another world.
  std::uint64_t source_hash = 0;
  std::string name;  // world name
  Vec3 gravity{0, 0, -9.8};
  double end_time = 1.0;  // s; default for `run` without --until
  // <max_particles>: the most fluid particles a world may ask for; load_world refuses one with
  // more, or one that would not fit in the machine's memory (scene/particle_budget).
  long max_particles = 10'000'000;
  std::string max_particles_location{};  // "FILE:LINE" of <max_particles>, when given
  // <escape_depth>: how far below the lowest thing in the world at the start a particle falls
  // before it is removed (sph::EscapeFloor), m; 0: one kernel support, 4 particle_radius.
  double escape_depth = 0.0;
  // The plugin's values for the parameter tables of the step, its solver and its forces
  // (sph/model.hpp, sph/solvers/, sph/forces/); those not given take their defaults there.
  ParameterValues parameters;
  std::string plugin_location{};  // "FILE:LINE" of the plugin element, for error messages
  std::vector<FluidPhase> fluids;
  std::vector<SolidConfig> solids;
  AirConfig air;
  OutputConfig output;
  TransportConfig transport;
  std::vector<Collision> static_collisions;
  std::vector<Model> models;  // non-static, in SDF order
  std::vector<Link> links;    // of non-static models, in SDF order
  std::vector<Joint> joints;  // of non-static models
  std::vector<ModelPlugin> controllers;
  double rigid_step = 0.001;  // s, <physics><max_step_size>
  std::vector<std::string> warnings;

  double particle_radius() const { return parameters.number(sph::kParticleRadius); }
};

}  // namespace hydrolink::scene

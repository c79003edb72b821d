// Plain, read-only description of a world as read from its SDF file: the fluid plugin's
// parameters, the fluids, every static collision shape and the moving models. Built once by load_world(), never changed
// during a run.
#pragma once

#include "hydrolink/parameter.hpp"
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

struct Collision {
  std::string model, link, name;
  // Collision frame in world coordinates (static collisions) or in its link's frame (links
  // of moving models).
  Pose pose = Pose::Identity();
  Shape shape;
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
  std::vector<Collision> collisions;   // poses relative to the link frame
  std::string location{};
};

struct Joint {
  std::string model, name, type, parent, child;
  // Revolute, continuous and prismatic joints have one degree of freedom a controller can drive;
  // other types have 0 here. Limits from <axis><limit>; SDF's "no limit" reads as infinity.
  int dofs = 0;
  double lower = -std::numeric_limits<double>::infinity();  // rad or m
  double upper = std::numeric_limits<double>::infinity();
  double effort = std::numeric_limits<double>::infinity();  // |effort| bound, N m or N
  // Of one-degree-of-freedom joints: the unit axis in the child link's frame, and <dynamics>.
  Vec3 axis = Vec3::UnitZ();
  double damping = 0.0;   // N m s/rad or N s/m
  double friction = 0.0;  // N m or N
  Pose pose_in_child = Pose::Identity();  // the joint frame, in the child link's frame
  std::string location{};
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
  std::string location{};  // "FILE:LINE" of the <block>, for error messages
};

struct FluidPhase {
  std::string name;
  ParameterValues material;  // for sph/material.hpp's table
  std::vector<Block> blocks;

  double density() const { return material.number(sph::kRestDensity); }      // kg/m^3
  double viscosity() const { return material.number(sph::kKinematicViscosity); }  // m^2/s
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
  std::string name;  // world name
  Vec3 gravity{0, 0, -9.8};
  double end_time = 1.0;  // s; default for `run` without --until
  // <max_particles>: the most fluid particles a world may ask for; load_world refuses one with
  // more, or one that would not fit in the machine's memory (scene/particle_budget).
  long max_particles = 10'000'000;
  std::string max_particles_location{};  // "FILE:LINE" of <max_particles>, when given
  // The plugin's values for the parameter tables of the step, its solver and its forces
  // (sph/model.hpp, sph/solvers/, sph/forces/); those not given take their defaults there.
  ParameterValues parameters;
  std::string plugin_location{};  // "FILE:LINE" of the plugin element, for error messages
  std::vector<FluidPhase> fluids;
  OutputConfig output;
  TransportConfig transport;
  std::vector<Collision> static_collisions;
  std::vector<Link> links;    // of non-static models, in SDF order
  std::vector<Joint> joints;  // of non-static models
  std::vector<ModelPlugin> controllers;
  double rigid_step = 0.001;  // s, <physics><max_step_size>
  std::vector<std::string> warnings;

  double particle_radius() const { return parameters.number(sph::kParticleRadius); }
};

}  // namespace hydrolink::scene

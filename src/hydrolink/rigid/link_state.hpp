// What the rigid world tells the fluid about a link, and what the fluid hands back, in world
// coordinates (the coupling contract of ../shared/ARCHITECTURE.md).
#pragma once

#include "hydrolink/types.hpp"

#include <Eigen/Geometry>

namespace hydrolink::rigid {


struct LinkState {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();  // link frame
  Vec3 center_of_mass = Vec3::Zero();
  Vec3 linear_velocity = Vec3::Zero();  // of the centre of mass
  Vec3 angular_velocity = Vec3::Zero();
};

// Of a one-degree-of-freedom joint (revolute, continuous, prismatic).
struct JointState {
  double position = 0.0;  // rad or m
  double velocity = 0.0;  // rad/s or m/s
};

struct Wrench {
  Vec3 force = Vec3::Zero();   // N
  Vec3 torque = Vec3::Zero();  // N m, about the centre of mass
};

}  // namespace hydrolink::rigid

// Outflow: a box that removes the particles of its fluid that enter it (the end of a channel, a
// drain under a long pour), so that a run can go on as long as the inflow does.
#pragma once

#include "hydrolink/sph/types.hpp"

#include <Eigen/Geometry>

#include <cstdint>

namespace hydrolink::sph {

struct SinkModel {
  Eigen::Isometry3d to_local = Eigen::Isometry3d::Identity();  // world to the box's centred frame
  Vec3 half_size = Vec3::Zero();
  std::uint8_t phase = 0;  // the fluid whose particles it takes

  bool takes(const Vec3f &x, std::uint8_t particle_phase) const {
    return particle_phase == phase &&
           ((to_local * x.cast<double>()).cwiseAbs().array() <= half_size.array()).all();
  }
};

// The outflow of last resort, for every fluid: under gravity, a particle lower than everything
// the world holds at the start (static surfaces, fluid, links, emitters) has nothing left to land
// on and only falls faster, cutting every step's CFL time step for nothing. Below this plane it
// has left the world (driver/build.cpp places it).
struct EscapeFloor {
  Vec3 up = Vec3::UnitZ();  // against gravity, unit
  double height = 0.0;      // m along `up`

  bool below(const Vec3f &x) const { return up.dot(x.cast<double>()) < height; }
};

}  // namespace hydrolink::sph

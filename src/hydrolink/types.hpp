// The project's vector types: Vec3 (double) for positions, velocities, forces and sums wherever
// they leave the fluid core, Vec3f (float) for the fluid's particle state (fast, SIMD-friendly).
#pragma once

#include <Eigen/Core>

namespace hydrolink {

using Vec3 = Eigen::Vector3d;
using Vec3f = Eigen::Vector3f;

}  // namespace hydrolink

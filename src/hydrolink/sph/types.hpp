// Numeric types of the fluid core: particle state in single precision (fast, SIMD-friendly),
// sums over bodies and the whole fluid in double.
#pragma once

#include <Eigen/Core>

namespace hydrolink::sph {

using Vec3f = Eigen::Vector3f;
using Vec3d = Eigen::Vector3d;

}  // namespace hydrolink::sph

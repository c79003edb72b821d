// Numeric types of the fluid core: particle state in single precision (Vec3f: fast,
// SIMD-friendly), sums over bodies and the whole fluid in double (Vec3).
#pragma once

#include "hydrolink/types.hpp"

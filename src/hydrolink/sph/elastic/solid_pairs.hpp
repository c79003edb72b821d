// The pairs of solid particles that may touch over a step: closer than `reach` now, from two
// solids, or from one solid but farther apart than `self_reach` at rest (its folds meeting,
// not the neighbours its elasticity already joins). Found on a grid of cells `reach` wide, in
// increasing (i, j), i < j, whatever the thread count.
#pragma once

#include "hydrolink/types.hpp"

#include <cstdint>
#include <span>
#include <utility>
#include <vector>

namespace hydrolink::sph {

std::vector<std::pair<std::uint32_t, std::uint32_t>> near_solid_pairs(
    std::span<const Vec3> x, std::span<const Vec3> rest, std::span<const std::uint32_t> body,
    double reach, double self_reach);

}  // namespace hydrolink::sph

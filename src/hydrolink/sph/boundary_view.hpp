// What the fluid core knows of boundaries: particles with a volume, indexed in a cell grid,
// and (for moving bodies) a velocity. Empty velocity means a static boundary.
#pragma once

#include "hydrolink/sph/cell_grid.hpp"
#include "hydrolink/sph/types.hpp"

#include <span>

namespace hydrolink::sph {

struct BoundaryView {
  std::span<const Vec3f> x;
  std::span<const float> volume;
  const CellGrid *grid = nullptr;
};

}  // namespace hydrolink::sph

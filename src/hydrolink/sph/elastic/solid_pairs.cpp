#include "hydrolink/sph/elastic/solid_pairs.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>

namespace hydrolink::sph {

std::vector<std::pair<std::uint32_t, std::uint32_t>> near_solid_pairs(
    std::span<const Vec3> x, std::span<const Vec3> rest, std::span<const std::uint32_t> body,
    double reach, double self_reach) {
  using Cell = std::array<std::int64_t, 3>;
  const auto cell_of = [reach](const Vec3 &p) {
    return Cell{static_cast<std::int64_t>(std::floor(p.x() / reach)),
                static_cast<std::int64_t>(std::floor(p.y() / reach)),
                static_cast<std::int64_t>(std::floor(p.z() / reach))};
  };
  std::map<Cell, std::vector<std::uint32_t>> cells;
  for (std::uint32_t i = 0; i < x.size(); ++i) cells[cell_of(x[i])].push_back(i);
  std::vector<std::pair<std::uint32_t, std::uint32_t>> out;
  for (std::uint32_t i = 0; i < x.size(); ++i) {
    const Cell c = cell_of(x[i]);
    for (std::int64_t dx = -1; dx <= 1; ++dx)
      for (std::int64_t dy = -1; dy <= 1; ++dy)
        for (std::int64_t dz = -1; dz <= 1; ++dz) {
          const auto it = cells.find({c[0] + dx, c[1] + dy, c[2] + dz});
          if (it == cells.end()) continue;
          for (const std::uint32_t j : it->second)
            if (j > i && (x[j] - x[i]).norm() < reach &&
                (body[j] != body[i] || (rest[j] - rest[i]).norm() > self_reach))
              out.emplace_back(i, j);
        }
  }
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace hydrolink::sph

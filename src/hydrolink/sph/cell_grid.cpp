#include "hydrolink/sph/cell_grid.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <tuple>

#include <omp.h>

namespace hydrolink::sph {
namespace {

std::uint64_t spread_bits(std::uint64_t v) {  // 21 bits -> every third bit of 63
  v &= 0x1fffff;
  v = (v | v << 32) & 0x1f00000000ffffull;
  v = (v | v << 16) & 0x1f0000ff0000ffull;
  v = (v | v << 8) & 0x100f00f00f00f00full;
  v = (v | v << 4) & 0x10c30c30c30c30c3ull;
  v = (v | v << 2) & 0x1249249249249249ull;
  return v;
}

// Coordinates wrap every 2^21 cells; cells that share a key are told apart by coordinate.
std::uint64_t morton_key(CellCoord c) {
  auto u = [](std::int32_t i) { return static_cast<std::uint64_t>(i) + (1u << 20); };
  return spread_bits(u(c.x)) | spread_bits(u(c.y)) << 1 | spread_bits(u(c.z)) << 2;
}

std::uint32_t hash(CellCoord c) {
  return static_cast<std::uint32_t>(c.x) * 73856093u ^ static_cast<std::uint32_t>(c.y) * 19349663u ^
         static_cast<std::uint32_t>(c.z) * 83492791u;
}

auto as_tuple(const CellCoord &c) { return std::tie(c.x, c.y, c.z); }

}  // namespace

CellCoord CellGrid::cell_of(const Vec3f &p) const {
  // Non-finite or absurd coordinates (a diverged particle, reported later by the time-step
  // check) go to one far cell instead of overflowing the integer conversion.
  auto coord = [&](float v) {
    const float f = std::floor(v * inv_cell_size_);
    return static_cast<std::int32_t>(f > -1e9f && f < 1e9f ? f : 1e9f);
  };
  return {coord(p.x()), coord(p.y()), coord(p.z())};
}

const std::vector<std::uint32_t> &CellGrid::sort_order(std::span<const Vec3f> points) {
  const std::size_t n = points.size();
  coords_.resize(n);
  keys_.resize(n);
  order_.resize(n);
  keys_tmp_.resize(n);
  order_tmp_.resize(n);
  std::uint64_t all_or = 0, all_and = ~0ull;
#pragma omp parallel for schedule(static) reduction(| : all_or) reduction(& : all_and)
  for (std::size_t i = 0; i < n; ++i) {
    coords_[i] = cell_of(points[i]);
    keys_[i] = morton_key(coords_[i]);
    order_[i] = static_cast<std::uint32_t>(i);
    all_or |= keys_[i], all_and &= keys_[i];
  }
  // LSD radix sort, 8 bits a pass; passes in which every key has the same digit are skipped.
  // Each thread counts and then moves its own contiguous part of the keys, its digits' places
  // following those of the parts before it: the result is the stable order, for any thread
  // count.
  const std::uint64_t varying = all_or ^ all_and;
  using Counts = std::array<std::uint32_t, 256>;
  std::vector<Counts> place(omp_get_max_threads());
#pragma omp parallel
  {
    const std::size_t t = omp_get_thread_num(), parts = omp_get_num_threads();
    const std::size_t begin = n * t / parts, end = n * (t + 1) / parts;
    for (int shift = 0; shift < 64; shift += 8) {
      if (((varying >> shift) & 0xff) == 0) continue;
      Counts &mine = place[t];
      mine.fill(0);
      for (std::size_t i = begin; i < end; ++i) ++mine[(keys_[i] >> shift) & 0xff];
#pragma omp barrier
#pragma omp single
      {
        std::uint32_t next = 0;
        for (int d = 0; d < 256; ++d)
          for (std::size_t p = 0; p < parts; ++p) {
            const std::uint32_t count = place[p][d];
            place[p][d] = next;
            next += count;
          }
      }
      for (std::size_t i = begin; i < end; ++i) {
        const std::uint32_t dst = mine[(keys_[i] >> shift) & 0xff]++;
        keys_tmp_[dst] = keys_[i];
        order_tmp_[dst] = order_[i];
      }
#pragma omp barrier
#pragma omp single
      {
        keys_.swap(keys_tmp_);
        order_.swap(order_tmp_);
      }
    }
  }
  // Distinct cells 2^21 apart share a key: order such runs by coordinate (rare).
  for (std::size_t b = 0; b < n;) {
    std::size_t e = b + 1;
    bool mixed = false;
    while (e < n && keys_[e] == keys_[b]) mixed |= !(coords_[order_[e]] == coords_[order_[b]]), ++e;
    if (mixed)
      std::stable_sort(order_.begin() + b, order_.begin() + e,
                       [&](std::uint32_t i, std::uint32_t j) {
                         return as_tuple(coords_[i]) < as_tuple(coords_[j]);
                       });
    b = e;
  }
  return order_;
}

void CellGrid::index(std::span<const Vec3f> points) {
  const std::size_t n = points.size();
  coords_.resize(n);
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) coords_[i] = cell_of(points[i]);
  cells_.clear();
  for (std::uint32_t i = 0; i < n; ++i) {
    const CellCoord c = coords_[i];
    if (cells_.empty() || !(cells_.back().coord == c)) cells_.push_back({c, {i, i}});
    cells_.back().range.end = i + 1;
  }
  if (bounding_box(0, kDensePerCell * cells_.size(), dense_box_))
    index_densely();
  else
    index_by_hash();
  mark_neighbourhoods();
}

bool CellGrid::bounding_box(int grow, std::uint64_t limit, Box &box) const {
  if (cells_.empty()) return false;
  auto coords = [](CellCoord c) { return std::array<std::int64_t, 3>{c.x, c.y, c.z}; };
  std::array<std::int64_t, 3> low = coords(cells_[0].coord), high = low;
  for (const Cell &cell : cells_) {
    const auto v = coords(cell.coord);
    for (int a = 0; a < 3; ++a) low[a] = std::min(low[a], v[a]), high[a] = std::max(high[a], v[a]);
  }
  std::uint64_t size = 1;
  for (int a = 0; a < 3; ++a) {
    low[a] -= grow, high[a] += grow;
    const auto n = static_cast<std::uint64_t>(high[a] - low[a] + 1);
    if (n > limit || size * n > limit) return false;
    size *= n;
  }
  auto coord = [](const std::array<std::int64_t, 3> &v) {
    return CellCoord{static_cast<std::int32_t>(v[0]), static_cast<std::int32_t>(v[1]),
                     static_cast<std::int32_t>(v[2])};
  };
  box.low = coord(low);
  box.extent = coord({high[0] - low[0] + 1, high[1] - low[1] + 1, high[2] - low[2] + 1});
  box.size = size;
  return true;
}

void CellGrid::index_densely() {
  table_.clear();
  dense_.assign(dense_box_.size, 0);
  for (std::uint32_t k = 0; k < cells_.size(); ++k)
    dense_[dense_box_.offset(cells_[k].coord)] = k + 1;
}

void CellGrid::index_by_hash() {
  dense_.clear();
  const std::uint32_t capacity = std::bit_ceil(static_cast<std::uint32_t>(2 * cells_.size() + 2));
  mask_ = capacity - 1;
  table_.assign(capacity, {});
  for (std::uint32_t k = 0; k < cells_.size(); ++k) {
    std::uint32_t s = hash(cells_[k].coord) & mask_;
    while (table_[s].cell != 0) s = (s + 1) & mask_;
    table_[s] = {cells_[k].coord, k + 1};
  }
}

void CellGrid::mark_neighbourhoods() {
  near_bits_.clear();
  marks_box_ = {};
  // No cells: nothing is near, marked by an empty box. Too far apart: no marks, all near.
  marked_ = neighbourhoods_ && (cells_.empty() || bounding_box(1, kMaxMarks, marks_box_));
  if (!marked_ || cells_.empty()) return;
  near_bits_.assign((marks_box_.size + 63) / 64, 0);
  for (const Cell &cell : cells_)
    for (int dz = -1; dz <= 1; ++dz)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          const auto bit = static_cast<std::uint64_t>(
              marks_box_.offset({cell.coord.x + dx, cell.coord.y + dy, cell.coord.z + dz}));
          near_bits_[bit >> 6] |= std::uint64_t{1} << (bit & 63);
        }
}

bool CellGrid::near(CellCoord c) const {
  if (!marked_) return true;
  const std::int64_t bit = marks_box_.offset(c);
  return bit >= 0 && (near_bits_[bit >> 6] >> (bit & 63) & 1u);
}

IndexRange CellGrid::find_by_hash(CellCoord c) const {
  if (cells_.empty()) return {};
  for (std::uint32_t s = hash(c) & mask_;; s = (s + 1) & mask_) {
    const Slot &slot = table_[s];
    if (slot.cell == 0) return {};
    if (slot.coord == c) return cells_[slot.cell - 1].range;
  }
}

}  // namespace hydrolink::sph

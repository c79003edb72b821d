// Compact hashing over an unbounded uniform grid (Ihmsen et al. 2011, "A parallel SPH
// implementation on multi-core CPUs", Sec. 4): only occupied cells are stored, in a table
// addressed by a hash of the integer cell coordinates, so the cost does not depend on how far
// apart the particles are. Points are kept sorted along a z-order (Morton) curve of their cells,
// which makes every cell a contiguous index range and neighbouring cells close in memory.
#pragma once

#include "hydrolink/sph/types.hpp"

#include <array>
#include <cstdint>
#include <span>
#include <vector>

namespace hydrolink::sph {

struct CellCoord {
  std::int32_t x, y, z;
  bool operator==(const CellCoord &) const = default;
};

struct IndexRange {
  std::uint32_t begin = 0, end = 0;
};

class CellGrid {
 public:
  // With neighbourhoods, index() also marks, one bit per cell of the occupied cells' bounding
  // box, the cells within one cell of an occupied one, so that near() can tell a searcher that
  // the 27 lookups around a cell would all miss. Worth it for a grid that is indexed rarely and
  // searched from many cells (the static walls: most fluid cells are far from them).
  explicit CellGrid(float cell_size, bool neighbourhoods = false)
      : cell_size_(cell_size), inv_cell_size_(1.0f / cell_size), neighbourhoods_(neighbourhoods) {}

  float cell_size() const { return cell_size_; }
  CellCoord cell_of(const Vec3f &p) const;

  // The stable order that sorts the points by cell along the z-order curve.
  const std::vector<std::uint32_t> &sort_order(std::span<const Vec3f> points);
  // Builds the cell table over points that are already in the order sort_order() gives.
  void index(std::span<const Vec3f> points);

  std::size_t cell_count() const { return cells_.size(); }
  CellCoord cell_coord(std::size_t k) const { return cells_[k].coord; }
  IndexRange cell_range(std::size_t k) const { return cells_[k].range; }
  // The points in cell c; empty when the cell holds none.
  IndexRange find(CellCoord c) const;
  // Whether c or one of the 26 cells around it may hold a point: exact where the marks exist,
  // else always true.
  bool near(CellCoord c) const;
  // Whether index() made the marks: asked for, and the bounding box within kMaxMarks cells.
  bool marks_neighbourhoods() const { return marked_; }
  static constexpr std::uint64_t kMaxMarks = std::uint64_t{1} << 27;  // 16 MiB of bits

 private:
  struct Cell {
    CellCoord coord;
    IndexRange range;
  };
  float cell_size_, inv_cell_size_;
  bool neighbourhoods_;
  // The marks: the occupied cells' bounding box grown by one cell, x fastest.
  bool marked_ = false;
  CellCoord low_{}, extent_{};
  std::vector<std::uint64_t> near_bits_;
  void mark_neighbourhoods();
  // The bit of the cell at (x, y, z) from low_, inside the marks' box.
  std::uint64_t mark_bit(std::int64_t x, std::int64_t y, std::int64_t z) const {
    return static_cast<std::uint64_t>((z * extent_.y + y) * extent_.x + x);
  }
  // A slot holds its cell's coordinates, so that a lookup, hit or miss, reads one array; most
  // lookups near walls and free surfaces miss.
  struct Slot {
    CellCoord coord;
    std::uint32_t cell;  // index into cells_ + 1, 0 = empty slot
  };
  std::vector<Cell> cells_;
  std::vector<Slot> table_;
  std::uint32_t mask_ = 0;
  // sort scratch
  std::vector<std::uint64_t> keys_, keys_tmp_;
  std::vector<std::uint32_t> order_, order_tmp_;
  std::vector<CellCoord> coords_;
};

}  // namespace hydrolink::sph

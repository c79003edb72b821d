// Compact hashing over an unbounded uniform grid (Ihmsen et al. 2011, "A parallel SPH
// implementation on multi-core CPUs", Sec. 4): only occupied cells are stored, in a table
// addressed by a hash of the integer cell coordinates, so the cost does not depend on how far
// apart the particles are. Where the occupied cells fill their bounding box well enough (a
// body of fluid, most walls), a dense table over that box replaces the hash table: a lookup is
// then one load. Points are kept sorted along a z-order (Morton) curve of their cells, which
// makes every cell a contiguous index range and neighbouring cells close in memory.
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
  IndexRange find(CellCoord c) const {
    if (!dense_.empty()) {
      const std::int64_t k = dense_box_.offset(c);
      return k >= 0 && dense_[k] != 0 ? cells_[dense_[k] - 1].range : IndexRange{};
    }
    return find_by_hash(c);
  }
  // Whether c or one of the 26 cells around it may hold a point: exact where the marks exist,
  // else always true.
  bool near(CellCoord c) const;
  // Whether index() made the marks: asked for, and the bounding box within kMaxMarks cells.
  bool marks_neighbourhoods() const { return marked_; }
  // Whether find() reads the dense table (else the hash table).
  bool looks_up_densely() const { return !dense_.empty(); }
  static constexpr std::uint64_t kMaxMarks = std::uint64_t{1} << 27;  // 16 MiB of bits

 private:
  struct Cell {
    CellCoord coord;
    IndexRange range;
  };
  // A box of cells, x fastest: low corner, extent and size.
  struct Box {
    CellCoord low{}, extent{};
    std::uint64_t size = 0;
    // Offset of the cell at c, or -1 outside the box.
    std::int64_t offset(CellCoord c) const {
      const std::int64_t x = std::int64_t{c.x} - low.x, y = std::int64_t{c.y} - low.y,
                         z = std::int64_t{c.z} - low.z;
      if (x < 0 || y < 0 || z < 0 || x >= extent.x || y >= extent.y || z >= extent.z) return -1;
      return (z * extent.y + y) * extent.x + x;
    }
  };
  // The occupied cells' bounding box grown by grow cells on every side; false if it would hold
  // more than limit cells.
  bool bounding_box(int grow, std::uint64_t limit, Box &box) const;
  float cell_size_, inv_cell_size_;
  bool neighbourhoods_;
  // The marks: one bit per cell of the occupied cells' bounding box grown by one cell.
  bool marked_ = false;
  Box marks_box_;
  std::vector<std::uint64_t> near_bits_;
  void mark_neighbourhoods();
  // Lookup by position in the occupied cells' bounding box where that box is at most
  // kDensePerCell times larger than the occupied cells (a fluid's, most walls'): one load
  // instead of probing the hash table, which is left empty then.
  static constexpr std::uint64_t kDensePerCell = 16;
  Box dense_box_;
  std::vector<std::uint32_t> dense_;  // index into cells_ + 1, 0 = empty cell
  void index_densely();
  void index_by_hash();
  // A slot holds its cell's coordinates, so that a lookup, hit or miss, reads one array; most
  // lookups near walls and free surfaces miss.
  struct Slot {
    CellCoord coord;
    std::uint32_t cell;  // index into cells_ + 1, 0 = empty slot
  };
  std::vector<Cell> cells_;
  std::vector<Slot> table_;
  IndexRange find_by_hash(CellCoord c) const;
  std::uint32_t mask_ = 0;
  // sort scratch
  std::vector<std::uint64_t> keys_, keys_tmp_;
  std::vector<std::uint32_t> order_, order_tmp_;
  std::vector<CellCoord> coords_;
};

}  // namespace hydrolink::sph

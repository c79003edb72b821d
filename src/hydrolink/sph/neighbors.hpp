// Neighbour lists of the fluid particles, towards other fluid particles and towards boundary
// particles, each entry carrying its kernel gradient so that the solver iterations never
// evaluate the kernel again. Built once per step from two CellGrids whose cell size is the
// kernel support (the boundary's: one per range of boundary particles).
#pragma once

#include "hydrolink/sph/boundary_view.hpp"
#include "hydrolink/sph/cell_grid.hpp"
#include "hydrolink/sph/types.hpp"

#include <cstdint>
#include <span>
#include <vector>

namespace hydrolink::sph {

// m_j grad W(x_i - x_j) = mass_grad_factor * (x_i - x_j), four bytes instead of twelve, and
// m_j W(x_i - x_j): every use multiplies the neighbour's mass in, so it is folded in here.
struct FluidPair {
  std::uint32_t j;
  float mass_grad_factor;
  float mass_kernel;
};
// For boundary pairs the boundary particle's volume is folded in the same way.
struct BoundaryPair {
  std::uint32_t b;
  float volume_grad_factor;
  float volume_kernel;
};

template <class Pair>
class PairLists {
 public:
  std::span<const Pair> of(std::size_t i) const { return {begin_[i], count_[i]}; }
  std::size_t particle_count() const { return count_.size(); }
  std::size_t pair_count() const;

  // Filled by find_neighbors(): one buffer per thread, each particle's pairs contiguous.
  void reset(std::size_t particles, int threads);
  std::vector<Pair> &buffer(int thread) { return buffers_[thread]; }
  void record(std::size_t i, int thread, std::uint32_t first, std::uint32_t count);
  void finish();

 private:
  std::vector<std::vector<Pair>> buffers_;
  std::vector<int> thread_;
  std::vector<std::uint32_t> first_, count_;
  std::vector<const Pair *> begin_;
};

struct Neighbors {
  PairLists<FluidPair> fluid;
  PairLists<BoundaryPair> boundary;
};

template <class Kernel>
void find_neighbors(const Kernel &kernel, std::span<const Vec3f> x, std::span<const float> mass,
                    const CellGrid &fluid_grid, const BoundaryView &boundary, Neighbors &out);

}  // namespace hydrolink::sph

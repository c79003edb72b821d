// Neighbour lists of the fluid particles, towards other fluid particles and towards boundary
// particles, each entry carrying its kernel gradient so that the solver iterations never
// evaluate the kernel again. Built once per step from two CellGrids whose cell size is the
// kernel support (the boundary's: one per range of boundary particles).
#pragma once

#include "hydrolink/sph/boundary_view.hpp"
#include "hydrolink/sph/candidates.hpp"
#include "hydrolink/sph/cell_grid.hpp"
#include "hydrolink/sph/types.hpp"

#include <algorithm>
#include <cstdint>
#include <memory>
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

  // A thread's pairs. A particle's pairs are written in one loop into room reserved for them
  // (no capacity check per pair, no zeroing of the room first), then committed. A cache line of
  // its own: the threads' buffers sit side by side in one vector, and each writes its size
  // after every particle.
  class alignas(64) Buffer {
   public:
    std::uint32_t size() const { return size_; }
    Pair *data() { return storage_.get(); }
    // Room for n more pairs after the committed ones; valid until the next call. Growth leaves
    // the new room uninitialised: it is written before it is read.
    Pair *reserve_more(std::size_t n) {
      if (capacity_ < size_ + n) {
        capacity_ = 2 * (size_ + n) + 64;
        auto grown = std::make_unique_for_overwrite<Pair[]>(capacity_);
        std::copy_n(storage_.get(), size_, grown.get());
        storage_ = std::move(grown);
      }
      return storage_.get() + size_;
    }
    void commit(std::uint32_t n) { size_ += n; }
    void clear() { size_ = 0; }

   private:
    std::unique_ptr<Pair[]> storage_;
    std::size_t capacity_ = 0;
    std::uint32_t size_ = 0;
  };

  // Filled by find_neighbors(): one buffer per thread, each particle's pairs contiguous.
  void reset(std::size_t particles, int threads);
  Buffer &buffer(int thread) { return buffers_[thread]; }
  void record(std::size_t i, int thread, std::uint32_t first, std::uint32_t count);
  void finish();

 private:
  std::vector<Buffer> buffers_;
  std::vector<int> thread_;
  std::vector<std::uint32_t> first_, count_;
  std::vector<const Pair *> begin_;
};

struct Neighbors {
  PairLists<FluidPair> fluid;
  PairLists<BoundaryPair> boundary;
  std::vector<Candidates> candidates;  // scratch: fluid and boundary, per thread
};

template <class Kernel>
void find_neighbors(const Kernel &kernel, std::span<const Vec3f> x, std::span<const float> mass,
                    const CellGrid &fluid_grid, const BoundaryView &boundary, Neighbors &out);

}  // namespace hydrolink::sph

#include "hydrolink/sph/neighbors.hpp"

#include "hydrolink/sph/kernel.hpp"

#include <omp.h>

namespace hydrolink::sph {

template <class Pair>
std::size_t PairLists<Pair>::pair_count() const {
  std::size_t n = 0;
  for (const Buffer &b : buffers_) n += b.size();
  return n;
}

template <class Pair>
void PairLists<Pair>::reset(std::size_t particles, int threads) {
  buffers_.resize(threads);
  for (Buffer &b : buffers_) b.clear();
  thread_.resize(particles);
  first_.resize(particles);
  count_.assign(particles, 0);
  begin_.resize(particles);
}

template <class Pair>
void PairLists<Pair>::record(std::size_t i, int thread, std::uint32_t first, std::uint32_t count) {
  thread_[i] = thread;
  first_[i] = first;
  count_[i] = count;
}

template <class Pair>
void PairLists<Pair>::finish() {  // buffers stop growing: pointers are stable from here on
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < count_.size(); ++i)
    begin_[i] = buffers_[thread_[i]].data() + first_[i];
}

template class PairLists<FluidPair>;
template class PairLists<BoundaryPair>;

template <class Kernel>
void find_neighbors(const Kernel &kernel, std::span<const Vec3f> x, std::span<const float> mass,
                    const CellGrid &fluid_grid, const BoundaryView &boundary_view, Neighbors &out) {
  const int threads = omp_get_max_threads();
  out.fluid.reset(x.size(), threads);
  out.boundary.reset(x.size(), threads);
  out.candidates.resize(2 * threads);
  const auto cells = static_cast<std::int64_t>(fluid_grid.cell_count());
  constexpr std::uint32_t kNotAFluidParticle = ~0u;
#pragma omp parallel
  {
    const int t = omp_get_thread_num();
    auto &fluid_pairs = out.fluid.buffer(t);
    auto &boundary_pairs = out.boundary.buffer(t);
    Candidates &fluid = out.candidates[2 * t], &boundary = out.candidates[2 * t + 1];
    // Cells next to walls have many more candidates than the rest: chunks handed out as threads
    // come free balance them. The pairs do not depend on which thread finds them.
#pragma omp for schedule(dynamic, 32)
    for (std::int64_t k = 0; k < cells; ++k) {
      const CellCoord c = fluid_grid.cell_coord(k);
      fluid.clear();
      fluid.gather(fluid_grid, c, x);
      boundary.clear();
      for (const BoundaryGrid &g : boundary_view.grids)
        if (g.grid && g.grid->near(c)) boundary.gather(*g.grid, c, boundary_view.x, g.first);
      const IndexRange own = fluid_grid.cell_range(k);
      for (std::uint32_t i = own.begin; i < own.end; ++i) {
        const std::uint32_t first_fluid = fluid_pairs.size();
        const std::uint32_t nf = fluid.append_within(kernel, x[i], i, mass, fluid_pairs);
        out.fluid.record(i, t, first_fluid, nf);
        const std::uint32_t first_boundary = boundary_pairs.size();
        const std::uint32_t nb = boundary.append_within(kernel, x[i], kNotAFluidParticle,
                                                        boundary_view.volume, boundary_pairs);
        out.boundary.record(i, t, first_boundary, nb);
      }
    }
  }
  out.fluid.finish();
  out.boundary.finish();
}

template void find_neighbors(const CubicKernel &, std::span<const Vec3f>, std::span<const float>,
                             const CellGrid &, const BoundaryView &, Neighbors &);
template void find_neighbors(const WendlandKernel &, std::span<const Vec3f>, std::span<const float>,
                             const CellGrid &, const BoundaryView &, Neighbors &);

}  // namespace hydrolink::sph

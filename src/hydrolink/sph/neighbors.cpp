#include "hydrolink/sph/neighbors.hpp"

#include "hydrolink/sph/kernel.hpp"

#include <omp.h>

namespace hydrolink::sph {

template <class Pair>
std::size_t PairLists<Pair>::pair_count() const {
  std::size_t n = 0;
  for (const auto &b : buffers_) n += b.size();
  return n;
}

template <class Pair>
void PairLists<Pair>::reset(std::size_t particles, int threads) {
  buffers_.resize(threads);
  for (auto &b : buffers_) b.clear();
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

namespace {

constexpr int kNeighbourCells = 27;

// The index ranges of the 27 cells around c that hold points.
int gather_ranges(const CellGrid &grid, CellCoord c, IndexRange *out) {
  int n = 0;
  for (int dz = -1; dz <= 1; ++dz)
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx) {
        const IndexRange r = grid.find({c.x + dx, c.y + dy, c.z + dz});
        if (r.end > r.begin) out[n++] = r;
      }
  return n;
}

}  // namespace

template <class Kernel>
void find_neighbors(const Kernel &kernel, std::span<const Vec3f> x, std::span<const float> mass,
                    const CellGrid &fluid_grid, std::span<const Vec3f> xb,
                    std::span<const float> volume_b, const CellGrid &boundary_grid,
                    Neighbors &out) {
  const float h2 = kernel.support() * kernel.support();
  const int threads = omp_get_max_threads();
  out.fluid.reset(x.size(), threads);
  out.boundary.reset(x.size(), threads);
  const auto cells = static_cast<std::int64_t>(fluid_grid.cell_count());
#pragma omp parallel
  {
    const int t = omp_get_thread_num();
    auto &fluid_pairs = out.fluid.buffer(t);
    auto &boundary_pairs = out.boundary.buffer(t);
    IndexRange fluid_ranges[kNeighbourCells], boundary_ranges[kNeighbourCells];
#pragma omp for schedule(static)
    for (std::int64_t k = 0; k < cells; ++k) {
      const CellCoord c = fluid_grid.cell_coord(k);
      const int nf = gather_ranges(fluid_grid, c, fluid_ranges);
      const int nb = gather_ranges(boundary_grid, c, boundary_ranges);
      const IndexRange own = fluid_grid.cell_range(k);
      for (std::uint32_t i = own.begin; i < own.end; ++i) {
        const Vec3f xi = x[i];
        // First the pairs, with the squared distance in the factor's slot; then the factors in
        // a flat loop the compiler vectorises.
        const auto first_fluid = static_cast<std::uint32_t>(fluid_pairs.size());
        for (int r = 0; r < nf; ++r)
          for (std::uint32_t j = fluid_ranges[r].begin; j < fluid_ranges[r].end; ++j) {
            const float d2 = (xi - x[j]).squaredNorm();
            if (d2 < h2 && j != i) fluid_pairs.push_back({j, d2, 0.0f});
          }
        const auto fluid_count = static_cast<std::uint32_t>(fluid_pairs.size()) - first_fluid;
        for (FluidPair *q = fluid_pairs.data() + first_fluid, *e = q + fluid_count; q != e; ++q) {
          const float r = std::sqrt(q->mass_grad_factor);
          q->mass_grad_factor = mass[q->j] * kernel.gradient_factor(r);
          q->mass_kernel = mass[q->j] * kernel.value(r);
        }
        out.fluid.record(i, t, first_fluid, fluid_count);

        const auto first_boundary = static_cast<std::uint32_t>(boundary_pairs.size());
        for (int r = 0; r < nb; ++r)
          for (std::uint32_t b = boundary_ranges[r].begin; b < boundary_ranges[r].end; ++b) {
            const float d2 = (xi - xb[b]).squaredNorm();
            if (d2 < h2) boundary_pairs.push_back({b, d2, 0.0f});
          }
        const auto boundary_count =
            static_cast<std::uint32_t>(boundary_pairs.size()) - first_boundary;
        for (BoundaryPair *q = boundary_pairs.data() + first_boundary, *e = q + boundary_count;
             q != e; ++q) {
          const float r = std::sqrt(q->volume_grad_factor);
          q->volume_grad_factor = volume_b[q->b] * kernel.gradient_factor(r);
          q->volume_kernel = volume_b[q->b] * kernel.value(r);
        }
        out.boundary.record(i, t, first_boundary, boundary_count);
      }
    }
  }
  out.fluid.finish();
  out.boundary.finish();
}

template void find_neighbors(const CubicKernel &, std::span<const Vec3f>, std::span<const float>,
                             const CellGrid &, std::span<const Vec3f>, std::span<const float>,
                             const CellGrid &, Neighbors &);
template void find_neighbors(const WendlandKernel &, std::span<const Vec3f>, std::span<const float>,
                             const CellGrid &, std::span<const Vec3f>, std::span<const float>,
                             const CellGrid &, Neighbors &);

}  // namespace hydrolink::sph

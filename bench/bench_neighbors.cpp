// Neighbour search alone (Google Benchmark): sorting, indexing and pair lists for a block of
// fluid on a jittered lattice next to a boundary wall, as in a running simulation.
#include "hydrolink/sph/cell_grid.hpp"
#include "hydrolink/sph/kernel.hpp"
#include "hydrolink/sph/neighbors.hpp"

#include <benchmark/benchmark.h>

#include <random>
#include <vector>

namespace {

using hydrolink::Vec3f;

void BM_FindNeighbors(benchmark::State &state) {
  const int side = static_cast<int>(state.range(0));
  const float r = 0.0125f, d = 2 * r, h = 4 * r;
  std::mt19937 rng(1);
  std::uniform_real_distribution<float> jitter(-0.1f * d, 0.1f * d);
  std::vector<Vec3f> x, xb;
  for (int i = 0; i < side; ++i)
    for (int j = 0; j < side; ++j)
      for (int k = 0; k < side; ++k)
        x.emplace_back(r + i * d + jitter(rng), r + j * d + jitter(rng), r + k * d + jitter(rng));
  for (int i = -2; i < 2 * side; ++i)
    for (int j = -2; j < 2 * side; ++j) xb.emplace_back(0.8f * d * i, 0.8f * d * j, -0.015f);
  std::vector<float> mass(x.size(), 1000 * d * d * d), volume(xb.size(), 0.8f * d * d * d);
  hydrolink::sph::CellGrid grid(h), boundary_grid(h);
  const auto border = boundary_grid.sort_order(xb);
  std::vector<Vec3f> sorted_b(xb.size());
  for (std::size_t i = 0; i < border.size(); ++i) sorted_b[i] = xb[border[i]];
  boundary_grid.index(sorted_b);
  hydrolink::sph::BoundaryView walls;
  walls.x = sorted_b;
  walls.volume = volume;
  walls.grids[0] = {&boundary_grid, 0};
  hydrolink::sph::Neighbors nb;
  const hydrolink::sph::CubicKernel kernel(h);
  const auto search = [&] {
    const auto order = grid.sort_order(x);
    std::vector<Vec3f> sorted(x.size());
    for (std::size_t i = 0; i < order.size(); ++i) sorted[i] = x[order[i]];
    grid.index(sorted);
    hydrolink::sph::find_neighbors(kernel, sorted, mass, grid, walls, nb);
  };
  search();  // untimed: in a simulation the pair buffers have their size from the steps before
  for (auto _ : state) {
    search();
    benchmark::DoNotOptimize(nb.fluid.pair_count());
  }
  state.SetItemsProcessed(state.iterations() * static_cast<int64_t>(x.size()));
  state.counters["pairs_per_particle"] =
      static_cast<double>(nb.fluid.pair_count()) / static_cast<double>(x.size());
}
BENCHMARK(BM_FindNeighbors)->Arg(20)->Arg(39)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

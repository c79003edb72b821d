// The candidate neighbours of the particles of one cell: the points of the 27 cells around it,
// in flat coordinate arrays, so that the distances from a particle to all of them are one
// vectorised loop; selecting the close ones follows. find_neighbors() keeps one per thread and
// grid from step to step, so that its storage is allocated once.
#pragma once

#include "hydrolink/sph/cell_grid.hpp"
#include "hydrolink/sph/types.hpp"

#include <bit>
#include <cstdint>
#include <span>
#include <vector>
#if defined(__AVX512F__)
#include <immintrin.h>
#endif

namespace hydrolink::sph {

class alignas(64) Candidates {  // per thread, side by side: a cache line of its own
 public:
  void clear() { n_ = 0; }

  // Adds the points of grid's cells around c; grid index j is point first + j.
  void gather(const CellGrid &grid, CellCoord c, std::span<const Vec3f> points,
              std::uint32_t first = 0) {
    for (int dz = -1; dz <= 1; ++dz)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          const IndexRange r = grid.find({c.x + dx, c.y + dy, c.z + dz});
          reserve(n_ + (r.end - r.begin));
          for (std::uint32_t j = first + r.begin; j < first + r.end; ++j, ++n_) {
            x_[n_] = points[j].x(), y_[n_] = points[j].y(), z_[n_] = points[j].z();
            index_[n_] = j;
          }
        }
  }

  // Appends {j, weight_j grad_factor, weight_j W} for every candidate j != self closer than the
  // kernel's support to p, in candidate order; returns how many. weight is m_j for fluid pairs,
  // V_b for boundary pairs.
  template <class Kernel, class Buffer>
  std::uint32_t append_within(const Kernel &kernel, const Vec3f &p, std::uint32_t self,
                              std::span<const float> weight, Buffer &pairs) {
    const float px = p.x(), py = p.y(), pz = p.z();
    float *__restrict d2 = d2_.data();
    const float *__restrict x = x_.data(), *__restrict y = y_.data(), *__restrict z = z_.data();
    for (std::uint32_t k = 0; k < n_; ++k) {
      const float dx = px - x[k], dy = py - y[k], dz = pz - z[k];
      d2[k] = dx * dx + dy * dy + dz * dz;
    }
    const std::uint32_t selected = select(kernel.support() * kernel.support(), self);
    // The kernel over the selected distances, in flat arrays so that the loop vectorises.
    const float *__restrict picked_d2 = picked_d2_.data();
    float *__restrict factor = factor_.data(), *__restrict value = value_.data();
    for (std::uint32_t k = 0; k < selected; ++k) {
      const float r = std::sqrt(picked_d2[k]);
      factor[k] = kernel.gradient_factor(r);
      value[k] = kernel.value(r);
    }
    auto *__restrict out = pairs.reserve_more(selected);
    for (std::uint32_t k = 0; k < selected; ++k) {
      const std::uint32_t j = picked_index_[k];
      out[k] = {j, weight[j] * factor[k], weight[j] * value[k]};
    }
    pairs.commit(selected);
    return selected;
  }

 private:
  // Copies {index, d^2} of the candidates j != self with d^2 < h2 to picked_*, in order. About
  // one candidate in seven is a neighbour: AVX-512 compresses sixteen at a time, without the
  // branch per candidate of the plain loop.
  std::uint32_t select(float h2, std::uint32_t self) {
    const float *__restrict d2 = d2_.data();
    const std::uint32_t *__restrict index = index_.data();
    float *__restrict picked_d2 = picked_d2_.data();
    std::uint32_t *__restrict picked_index = picked_index_.data();
    std::uint32_t picked = 0;
#if defined(__AVX512F__)
    const __m512 limit = _mm512_set1_ps(h2);
    const __m512i excluded = _mm512_set1_epi32(static_cast<int>(self));
    for (std::uint32_t k = 0; k < n_; k += 16) {
      const __mmask16 valid = n_ - k >= 16 ? 0xffff : (1u << (n_ - k)) - 1;
      const __m512 d = _mm512_maskz_loadu_ps(valid, d2 + k);
      const __m512i j = _mm512_maskz_loadu_epi32(valid, index + k);
      const __mmask16 keep = _mm512_mask_cmp_ps_mask(valid, d, limit, _CMP_LT_OQ) &
                             _mm512_cmpneq_epi32_mask(j, excluded);
      // Compressing into a register and storing all sixteen lanes is fast on every AVX-512
      // core; a compressing store to memory is microcoded on AMD Zen 4.
      _mm512_storeu_ps(picked_d2 + picked, _mm512_maskz_compress_ps(keep, d));
      _mm512_storeu_si512(picked_index + picked, _mm512_maskz_compress_epi32(keep, j));
      picked += static_cast<std::uint32_t>(std::popcount(static_cast<unsigned>(keep)));
    }
#else
    for (std::uint32_t k = 0; k < n_; ++k)
      if (d2[k] < h2 && index[k] != self)
        picked_d2[picked] = d2[k], picked_index[picked++] = index[k];
#endif
    return picked;
  }

  void reserve(std::size_t n) {
    if (n <= x_.size()) return;
    const std::size_t size = 2 * n + 64;  // at least 16 over n: select() stores whole vectors
    for (auto *v : {&x_, &y_, &z_, &d2_, &picked_d2_, &factor_, &value_}) v->resize(size);
    index_.resize(size), picked_index_.resize(size);
  }
  std::uint32_t n_ = 0;
  std::vector<float> x_, y_, z_, d2_, picked_d2_, factor_, value_;
  std::vector<std::uint32_t> index_, picked_index_;
};

}  // namespace hydrolink::sph

// Parallel loops and reductions whose results do not depend on the thread count: sums are
// taken over fixed blocks in a fixed order, so a run is bit-identical for any --threads.
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <span>
#include <type_traits>
#include <vector>

namespace hydrolink::sph {

inline constexpr std::size_t kReductionBlock = 2048;

// Sum of f(i) for i in [0, n), deterministic: in double for a scalar f, else in f's own type
// (a fixed-size Eigen vector of doubles, to take several sums in one pass).
template <class F>
auto deterministic_sum(std::size_t n, F &&f) {
  using Value = decltype(f(std::size_t{0}));
  using Sum = std::conditional_t<std::is_arithmetic_v<Value>, double, Value>;
  const auto zero = [] {
    if constexpr (std::is_arithmetic_v<Sum>)
      return Sum(0);
    else
      return Sum(Sum::Zero());
  };
  const std::size_t blocks = (n + kReductionBlock - 1) / kReductionBlock;
  std::vector<Sum> partial(blocks, zero());
#pragma omp parallel for schedule(static)
  for (std::size_t b = 0; b < blocks; ++b) {
    Sum s = zero();
    const std::size_t end = std::min(n, (b + 1) * kReductionBlock);
    for (std::size_t i = b * kReductionBlock; i < end; ++i) s += f(i);
    partial[b] = s;
  }
  Sum total = zero();
  for (const Sum &p : partial) total += p;
  return total;
}

// Index of the largest f(i) (the first one on ties); n must be > 0. NaN counts as largest so
// that a diverged particle is the one reported.
template <class F>
std::size_t deterministic_argmax(std::size_t n, F &&f) {
  const std::size_t blocks = (n + kReductionBlock - 1) / kReductionBlock;
  std::vector<std::size_t> best(blocks);
  auto larger = [](float a, float b) { return (a != a && b == b) || a > b; };
#pragma omp parallel for schedule(static)
  for (std::size_t b = 0; b < blocks; ++b) {
    const std::size_t end = std::min(n, (b + 1) * kReductionBlock);
    std::size_t k = b * kReductionBlock;
    float vk = f(k);
    for (std::size_t i = k + 1; i < end; ++i) {
      const float vi = f(i);
      if (larger(vi, vk)) k = i, vk = vi;
    }
    best[b] = k;
  }
  std::size_t k = best[0];
  float vk = f(k);
  for (std::size_t b = 1; b < blocks; ++b) {
    const float vb = f(best[b]);
    if (larger(vb, vk)) k = best[b], vk = vb;
  }
  return k;
}

// a[i] = old a[order[i]], in parallel; tmp is scratch (kept to spare allocations).
template <class T>
void reorder(std::vector<T> &a, std::span<const std::uint32_t> order, std::vector<T> &tmp) {
  tmp.resize(order.size());
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < order.size(); ++i) tmp[i] = a[order[i]];
  a.swap(tmp);
}

}  // namespace hydrolink::sph

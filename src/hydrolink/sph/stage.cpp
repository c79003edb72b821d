#include "hydrolink/sph/stage.hpp"

#include "hydrolink/sph/parallel.hpp"

namespace hydrolink::sph {

void Stage::permute(std::span<const std::uint32_t> order) {
  std::vector<float> tmp;
  for (std::vector<float> &a : state_)
    if (!a.empty()) reorder(a, order, tmp);
}

void Stage::resize(std::size_t n) {
  for (std::vector<float> &a : state_)
    if (!a.empty()) a.resize(n, 0.0f);
}

std::vector<float> &Stage::state(std::size_t k, std::size_t n) {
  std::vector<float> &a = state_[k];
  if (a.size() != n) a.resize(n, 0.0f);
  return a;
}

}  // namespace hydrolink::sph

#include "hydrolink/sph/particles.hpp"

#include "hydrolink/sph/parallel.hpp"

#include <algorithm>
#include <numeric>
#include <tuple>

namespace hydrolink::sph {

void FluidParticles::add(const Vec3f &position, float m, float rho0, float nu,
                         std::uint8_t phase_index) {
  id.push_back(static_cast<std::int32_t>(x.size()));
  x.push_back(position);
  v.push_back(Vec3f::Zero());
  a.push_back(Vec3f::Zero());
  density.push_back(rho0);
  pressure.push_back(0.0f);
  mass.push_back(m);
  rest_density.push_back(rho0);
  viscosity.push_back(nu);
  phase.push_back(phase_index);
}

void FluidParticles::permute(std::span<const std::uint32_t> order) {
  std::apply(
      [&](auto &...arrays) {
        (
            [&](auto &array) {
              std::remove_reference_t<decltype(array)> tmp;
              reorder(array, order, tmp);
            }(arrays),
            ...);
      },
      arrays());
}

std::vector<std::uint32_t> FluidParticles::remove_if(const std::vector<bool> &remove) {
  std::vector<std::uint32_t> keep;
  for (std::uint32_t i = 0; i < remove.size(); ++i)
    if (!remove[i]) keep.push_back(i);
  if (keep.size() != size()) permute(keep);
  return keep;
}

std::vector<std::uint32_t> FluidParticles::id_order() const {
  std::vector<std::uint32_t> order(size());
  std::iota(order.begin(), order.end(), 0u);
  std::sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) { return id[a] < id[b]; });
  return order;
}

}  // namespace hydrolink::sph

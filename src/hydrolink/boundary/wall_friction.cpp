#include "hydrolink/boundary/wall_friction.hpp"

#include "hydrolink/boundary/wall_offset.hpp"
#include "hydrolink/sph/forces/morris_laplacian.hpp"

#include <cmath>

namespace hydrolink::boundary {

double wall_friction_scale(const sph::AnyKernel &kernel, double d, double s) {
  const double surface = wall_offset(kernel, d, s);  // above the layer
  return std::visit(
      [&](const auto &k) {
        const double h = k.support(), eps = 0.01 * h * h;
        const int nb = static_cast<int>(std::ceil(h / s)) + 1;
        double layer = 0.0;  // sum of W over the boundary lattice, seen from one of its points
        for (int i = -nb; i <= nb; ++i)
          for (int j = -nb; j <= nb; ++j)
            layer += k.value(static_cast<float>(s * std::sqrt(double(i * i + j * j))));
        const double boundary_volume = 1.0 / layer, fluid_volume = 1.0 / sph::lattice_sum(k, d);
        // The wall stress per unit gamma nu rho0 on the fluid layers above the wall (first at
        // surface + d / 2), from the wall term c (dv . x) x with dv = gamma (z - surface) e_x, per
        // unit area (1 / d^2 particles per layer), averaged over 8 x 8 positions in a cell.
        constexpr int kSamples = 8;
        double stress = 0.0;
        for (int a = 0; a < kSamples; ++a)
          for (int b = 0; b < kSamples; ++b)
            for (double z = surface + 0.5 * d; z < h; z += d)
              for (int i = -nb; i <= nb; ++i)
                for (int j = -nb; j <= nb; ++j) {
                  const double x = (i + (a + 0.5) / kSamples) * s;
                  const double y = (j + (b + 0.5) / kSamples) * s, r2 = x * x + y * y + z * z;
                  if (r2 >= h * h) continue;
                  const double g = k.gradient_factor(static_cast<float>(std::sqrt(r2)));
                  stress += sph::kDimensionFactor * boundary_volume * g / (r2 + eps) *
                            (z - surface) * x * x * fluid_volume / (d * d);
                }
        stress /= kSamples * kSamples;
        return -1.0 / stress;  // g < 0: the wall term pulls back
      },
      kernel);
}

}  // namespace hydrolink::boundary

#include "hydrolink/boundary/wall_offset.hpp"

#include <cmath>

namespace hydrolink::boundary {

double layer_weight(const sph::AnyKernel &kernel, double s, double z) {
  return std::visit(
      [&](const auto &k) {
        const int nb = static_cast<int>(std::ceil(k.support() / s));
        double sum = 0.0;
        for (int i = -nb; i <= nb; ++i)
          for (int j = -nb; j <= nb; ++j) {
            const double x = i * s, y = j * s;
            sum += k.value(static_cast<float>(std::sqrt(x * x + y * y + z * z)));
          }
        return sum;
      },
      kernel);
}

double wall_offset(const sph::AnyKernel &kernel, double d, double s) {
  return std::visit(
      [&](const auto &k) {
        const double h = k.support();
        auto w = [&](double x, double y, double z) {
          return static_cast<double>(k.value(static_cast<float>(std::sqrt(x * x + y * y + z * z))));
        };
        const int nf = static_cast<int>(std::ceil(h / d));
        // Fluid half-lattice seen from a particle of its first layer, in units of rho0, with the
        // particle volume that makes the full lattice exactly rest density (see fill_blocks).
        double fluid = 0.0;
        for (int i = -nf; i <= nf; ++i)
          for (int j = -nf; j <= nf; ++j)
            for (int l = 0; l <= nf; ++l) fluid += w(i * d, j * d, l * d);
        fluid /= sph::lattice_sum(k, d);
        auto layer = [&](double z) { return layer_weight(kernel, s, z); };
        const double volume = 1.0 / layer(0.0);
        // rho(z) decreases with z: bisect for rho(z0) = 1 on [0, h].
        double lo = 0.0, hi = h;
        for (int it = 0; it < 60; ++it) {
          const double z = 0.5 * (lo + hi);
          (fluid + volume * layer(z) > 1.0 ? lo : hi) = z;
        }
        return 0.5 * (lo + hi) - 0.5 * d;
      },
      kernel);
}

}  // namespace hydrolink::boundary

// Hydrostatic tank: a column of water 24 particles deep settles at rest; its pressure must be
// rho g h at every depth, the fluid incompressible and every particle inside the tank.
#include "validation_support.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

namespace hydrolink {
namespace {

struct Tank {
  double side = 0.16, floor = 0.0;  // inner walls at 0 and side on x and y
};

struct Measured {
  std::vector<double> depth, pressure, expected;
  double mean_density_error = 0.0;  // fraction, average over the settled interval
  int particles_outside = 0;  // particle-steps with a centre beyond the wall's boundary particles
  double deepest = 1e9;       // smallest distance of a particle centre inside the walls
  double radius = 0.0;
};

// Probes: depths below the free surface, each a one-diameter-thick layer.
const std::vector<double> kProbeDepths = {0.04, 0.08, 0.12, 0.16, 0.19};

Measured settle(const char *solver, double end_time) {
  scene::WorldConfig config = testing::test_world("hydrostatic_tank.sdf");
  config.parameters.set("solver", solver);
  auto world = driver::build_world(config);
  const Tank tank;
  const double g = config.gravity.norm(), rho0 = config.fluids[0].density();
  const double r = config.particle_radius(), h = 4.0 * r;
  const auto &p = world->fluid.particles();
  const double offset = world->boundary.walls().offset();
  // Free surface at rest: the fluid's volume at rest density over the tank's area.
  double mass = 0.0;
  for (float m : p.mass) mass += m;
  const double surface = tank.floor + mass / rho0 / (tank.side * tank.side);

  std::vector<double> sum(kProbeDepths.size(), 0.0);
  std::vector<long> count(kProbeDepths.size(), 0);
  Measured out;
  long error_samples = 0;
  auto observe = [&](const driver::World &w, const sph::StepStats &stats) {
    const auto &q = w.fluid.particles();
    for (std::size_t i = 0; i < q.size(); ++i) {
      const auto &x = q.x[i];
      const Eigen::Vector3d c = x.cast<double>();
      const double inside =
          std::min({c.x(), tank.side - c.x(), c.y(), tank.side - c.y(), c.z() - tank.floor});
      out.deepest = std::min(out.deepest, inside);
      if (inside < -offset) ++out.particles_outside;
    }
    if (w.fluid.time() < 0.5 * end_time) return;  // settling
    out.mean_density_error += stats.density_error;
    ++error_samples;
    for (std::size_t i = 0; i < q.size(); ++i) {
      const auto &x = q.x[i];
      // Away from the side walls by a kernel support: a probe in the open fluid.
      if (x.x() < h || x.x() > tank.side - h || x.y() < h || x.y() > tank.side - h) continue;
      for (std::size_t k = 0; k < kProbeDepths.size(); ++k)
        if (std::abs(surface - kProbeDepths[k] - x.z()) < r) sum[k] += q.pressure[i], ++count[k];
    }
  };
  testing::run_in_memory(*world, end_time, observe);
  out.mean_density_error /= std::max<long>(error_samples, 1);
  out.radius = r;
  for (std::size_t k = 0; k < kProbeDepths.size(); ++k) {
    out.depth.push_back(kProbeDepths[k]);
    out.pressure.push_back(count[k] ? sum[k] / count[k] : 0.0);
    out.expected.push_back(rho0 * g * kProbeDepths[k]);
    std::printf("  depth %.3f m: pressure %8.1f Pa, rho g h %8.1f Pa, ratio %.4f (%ld samples)\n",
                kProbeDepths[k], out.pressure.back(), out.expected.back(),
                out.pressure.back() / out.expected.back(), count[k]);
  }
  std::printf(
      "  mean density error %.4f %%, particles through a wall %d, closest centre %.5f m "
      "from a wall (particle radius %.4f m)\n",
      100.0 * out.mean_density_error, out.particles_outside, out.deepest, r);
  return out;
}

void expect_at_rest(const Measured &m, double density_error, double pressure_error) {
  EXPECT_LT(m.mean_density_error, density_error);
  for (std::size_t k = 0; k < m.depth.size(); ++k)
    EXPECT_NEAR(m.pressure[k], m.expected[k], pressure_error * m.expected[k])
        << "depth " << m.depth[k];
  EXPECT_EQ(m.particles_outside, 0);
  EXPECT_GT(m.deepest, -m.radius);  // no centre more than a radius into a wall
}

TEST(Hydrostatic, DfsphSettlesToRhoGH) {
  expect_at_rest(settle("dfsph", 1.2), 0.001, 0.05);
}

// The same bounds as DFSPH: IISPH solves the same incompressibility condition.
TEST(Hydrostatic, IisphSettlesToRhoGH) {
  expect_at_rest(settle("iisph", 1.2), 0.001, 0.05);
}

// WCSPH is compressible by design: the Tait equation with c = 10 x the free-fall speed over the
// 0.24 m column (21.7 m/s) lets the density rise by g h / c^2 = 0.5 % at the floor, 0.25 % on
// average, and acoustic waves (period 4 H / c = 0.044 s) ring through the column; pressure is
// averaged over the last 0.3 s, about seven periods, so it is held to 8 % and density to 0.5 %.
TEST(Hydrostatic, WcsphSettlesToRhoGH) {
  expect_at_rest(settle("wcsph", 0.6), 0.005, 0.08);
}

}  // namespace
}  // namespace hydrolink

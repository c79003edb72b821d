// A blob of fluid in free fall with no boundary, for every registered pressure solver and both
// viscosity methods: every
// internal force (pressure, viscosity, XSPH) comes in equal and opposite pairs, so the total
// momentum must be M g t exactly, up to single-precision round-off.
#include "hydrolink/sph/solvers/registry.hpp"
#include "validation_support.hpp"

#include <gtest/gtest.h>

#include <cstdio>

namespace hydrolink {
namespace {

TEST(FreeFall, MomentumIsMgt) {
  for (const std::string viscosity : {"explicit", "implicit"})
    for (const sph::PressureSolverEntry &solver : sph::pressure_solvers()) {
      scene::WorldConfig config = testing::test_world("free_fall.sdf");
      config.parameters.set("solver", std::string(solver.name));
      config.parameters.set("viscosity_method", viscosity);
      auto world = driver::build_world(config);
      const auto &p = world->fluid.particles();
      double mass = 0.0;
      for (float m : p.mass) mass += m;
      double worst = 0.0;
      auto observe = [&](const driver::World &w, const sph::StepStats &) {
        Eigen::Vector3d momentum = Eigen::Vector3d::Zero();
        for (std::size_t i = 0; i < p.size(); ++i) momentum += p.mass[i] * p.v[i].cast<double>();
        const Eigen::Vector3d expected = mass * config.gravity * w.fluid.time();
        worst = std::max(worst, (momentum - expected).norm() / expected.norm());
      };
      const auto totals = testing::run_in_memory(*world, 0.2, observe);
      std::printf("  %s, %s viscosity: %zu steps, largest relative momentum error %.3g\n",
                  std::string(solver.name).c_str(), viscosity.c_str(), totals.steps, worst);
      EXPECT_LT(worst, 1e-4);
    }
}

}  // namespace
}  // namespace hydrolink

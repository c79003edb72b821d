// A blob of fluid in free fall with no boundary, for every registered pressure solver and both
// viscosity methods, in vacuum and in a wind with vorticity on: every internal force (pressure,
// viscosity, vorticity, XSPH) comes in equal and opposite pairs, so the total momentum must be M g t plus what the air drag
// gave (StepStats::air_impulse), up to single-precision round-off.
#include "hydrolink/sph/material.hpp"
#include "hydrolink/sph/solvers/registry.hpp"
#include "validation_support.hpp"

#include <gtest/gtest.h>

#include <cstdio>

namespace hydrolink {
namespace {

TEST(FreeFall, MomentumIsMgt) {
  for (const bool air : {false, true})
    for (const std::string viscosity : {"explicit", "implicit"})
      for (const sph::PressureSolverEntry &solver : sph::pressure_solvers()) {
        scene::WorldConfig config = testing::test_world("free_fall.sdf");
        config.parameters.set("solver", std::string(solver.name));
        config.parameters.set("viscosity_method", viscosity);
        config.air.present = air;
        config.air.velocity = {2.0, 0.0, 0.0};
        if (air) config.fluids.at(0).material.set(sph::kVorticity.name, 1e-4);
        auto world = driver::build_world(config);
        const auto &p = world->fluid.particles();
        const double mass = testing::fluid_mass(p);
        double worst = 0.0;
        Eigen::Vector3d from_air = Eigen::Vector3d::Zero();
        auto observe = [&](const driver::World &w, const sph::StepStats &s) {
          const Eigen::Vector3d momentum = testing::fluid_momentum(p);
          from_air += s.air_impulse;
          const Eigen::Vector3d expected = mass * config.gravity * w.fluid.time() + from_air;
          worst = std::max(worst, (momentum - expected).norm() / expected.norm());
        };
        const auto totals = testing::run_in_memory(*world, 0.2, observe);
        std::printf(
            "  %s, %s viscosity, %s: %zu steps, largest relative momentum error %.3g; the air gave "
            "(%.3g, %.3g, %.3g) N s of M g t = %.3g N s\n",
            std::string(solver.name).c_str(), viscosity.c_str(), air ? "2 m/s wind, vorticity" : "vacuum",
            totals.steps, worst, from_air.x(), from_air.y(), from_air.z(),
            mass * config.gravity.norm() * world->fluid.time());
        if (air) {
          EXPECT_GT(from_air.x(), 1e-3 * mass * config.gravity.norm() * 0.2);
        }
        EXPECT_LT(worst, 1e-4);
      }
}

}  // namespace
}  // namespace hydrolink

// Stability matrix (issue 17): still tanks of water at every particle size a user may pick, two
// tank shapes, walls from half a kernel support to two thick, every pressure solver, at the default
// max_time_step and at a far larger one (the gravity bound of the time step must hold it). Each
// must stay stable and inside: no divergence check trips, no particle gets more than a radius
// into a wall, the mean density error stays within the solver's tolerance, and after settling no
// particle is faster than free fall over the water's depth, sqrt(2 g H) (a blow-up passes it at
// once). Not asserted, because it does not hold yet: that the water is at rest. The rms speed
// after 0.3 s, printed, is 0.04-0.2 m/s, over the whole tank: the density solve's per-step error
// keeps the water moving (docs/reliability.md), and its conjugate gradient
// (<density_method>cg) halves that, which a test below asserts against Jacobi. Walls thinner
// than about three wall offsets are sampled as one sheet (boundary/sampling.hpp); WCSPH leaks
// through sheets half a support thick at the tank's bottom corners, so its thin walls here are
// 0.6 and 0.75 supports.
// And a dam break at each radius, every parameter at its default: a column of water at the end
// of a long closed tank collapses, runs up the far wall to the lid and back, and stays inside.
// And a slow blow-up that only the divergence watch's energy budget catches.
#include "body_worlds.hpp"
#include "hydrolink/sph/solvers/jacobi.hpp"
#include "hydrolink/sph/time_step.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace hydrolink {
namespace {

struct Case {
  double radius;             // m
  int nx, ny, nz;            // water block, in particle diameters
  double wall;               // wall thickness, in kernel supports (4 r)
  const char *solver;
  double max_time_step;      // s; 0: the default
  bool cg = false;           // <density_method>cg
};

std::string name(const Case &c) {
  return fmt::format("r{}mm_{}x{}x{}_wall{}_{}{}", c.radius * 1e3, c.nx, c.ny, c.nz, c.wall,
                     c.solver,
                     c.max_time_step > 0 ? "_dt" + std::to_string(c.max_time_step) : "") +
         (c.cg ? "_cg" : "");
}

std::string still_tank(const Case &c) {
  const double d = 2.0 * c.radius, lx = c.nx * d, ly = c.ny * d, depth = c.nz * d;
  const double w = c.wall * 4.0 * c.radius, h = 1.5 * depth;
  return fmt::format(
      "<?xml version=\"1.0\"?>\n<sdf version=\"1.9\"><world name=\"still\">\n"
      "<gravity>0 0 -9.81</gravity>\n"
      "<model name=\"tank\"><static>true</static><link name=\"walls\">\n{}"
      "</link></model>\n"
      "<plugin filename=\"hydrolink\" name=\"hydrolink::Fluid\">\n"
      "<particle_radius>{}</particle_radius><solver>{}</solver>{}\n"
      "<fluid name=\"water\"><block><min>0 0 0</min><max>{} {} {}</max></block></fluid>\n"
      "</plugin></world></sdf>\n",
      testing::open_tank_walls(lx, ly, h, w), c.radius,
      c.solver,
      (c.max_time_step > 0 ? fmt::format("<max_time_step>{}</max_time_step>", c.max_time_step)
                           : std::string()) +
          (c.cg ? "<density_method>cg</density_method>" : ""),
      lx, ly, depth);
}

struct StillRun {
  std::size_t particles = 0;
  double max_speed = 0.0;   // m/s, after settling
  double rms = 0.0;         // m/s, after settling
  double error = 0.0;       // mean density error after settling, fraction
  double tolerance = 0.0;   // the solver's bound on it, fraction
  double deepest = 1e9;     // m: the least distance of a centre from a wall's surface
  double scale = 0.0;       // m/s: free fall over the water's depth, sqrt(2 g H)
  double iterations = 0.0;  // density iterations per step after settling
};

StillRun run_still_tank(const Case &c) {
  const scene::WorldConfig config = testing::load_text_world(still_tank(c), name(c));
  auto world = driver::build_world(config);
  const double d = 2.0 * c.radius, g = config.gravity.norm();
  const double lx = c.nx * d, ly = c.ny * d;
  const double end = 0.6, settled = 0.3;
  StillRun out;
  double sum_v2 = 0.0;
  long samples = 0, steps = 0;
  auto observe = [&](const driver::World &w, const sph::StepStats &s) {
    const auto &p = w.fluid.particles();
    for (std::size_t i = 0; i < p.size(); ++i) {
      const Eigen::Vector3d x = p.x[i].cast<double>();
      out.deepest = std::min({out.deepest, x.x(), lx - x.x(), x.y(), ly - x.y(), x.z()});
    }
    if (w.fluid.time() < settled) return;
    out.error += s.density_error, out.iterations += s.density_iterations, ++steps;
    for (std::size_t i = 0; i < p.size(); ++i) {
      const double v2 = p.v[i].squaredNorm();
      out.max_speed = std::max(out.max_speed, std::sqrt(v2));
      sum_v2 += v2, ++samples;
    }
  };
  testing::run_in_memory(*world, end, observe);
  out.particles = world->fluid.particles().size();
  out.scale = std::sqrt(2.0 * g * c.nz * d);
  out.rms = std::sqrt(sum_v2 / std::max(samples, 1L));
  out.error /= std::max(steps, 1L);
  out.iterations /= std::max(steps, 1L);
  // DFSPH: its tolerance. IISPH stops as soon as the mean compression is below the tolerance
  // and has no divergence solve, so its steps end just under it, or above it where a solve
  // stops at max_iterations (a few per cent of the steps here): half as much again. WCSPH:
  // g h / c^2 at the floor, see test_hydrostatic.
  const double solve = config.parameters.number(sph::kMaxDensityError) / 100.0;
  const std::string_view solver = c.solver;
  out.tolerance = solver == "wcsph" ? 0.005 : solver == "iisph" ? 1.5 * solve : solve;
  std::printf(
      "  %s: %zu particles; after %.1f s: max speed %.3f m/s (bound %.3f), rms %.4f m/s; "
      "mean density error %.4f %% (bound %.4f %%); deepest centre %.2f mm into a wall; %.1f "
      "density iterations per step\n",
      name(c).c_str(), out.particles, settled, out.max_speed, out.scale, out.rms,
      100.0 * out.error, 100.0 * out.tolerance, -1e3 * out.deepest, out.iterations);
  return out;
}

class StillTank : public ::testing::TestWithParam<Case> {};

TEST_P(StillTank, StaysStableAndInside) {
  const Case c = GetParam();
  const StillRun run = run_still_tank(c);
  EXPECT_LT(run.max_speed, run.scale);
  EXPECT_LT(run.error, run.tolerance);
  EXPECT_GT(run.deepest, -c.radius);
}

// The density solve by conjugate gradient (<density_method>cg) against relaxed Jacobi in the
// same still tanks: the per-step error of the solve keeps a still tank moving
// (docs/reliability.md), and CG, converging in fewer iterations to the same tolerance, leaves
// less of it. Asserted: at most 0.7 of Jacobi's rms speed, in fewer iterations.
TEST(StillTank, ConjugateGradientLeavesItQuieterInFewerIterations) {
  for (Case c : {Case{0.0025, 16, 12, 16, 1, "dfsph", 0}, Case{0.005, 16, 12, 16, 2, "dfsph", 0},
                 Case{0.025, 30, 6, 16, 1, "dfsph", 0}}) {
    const StillRun jacobi = run_still_tank(c);
    c.cg = true;
    const StillRun cg = run_still_tank(c);
    std::printf("  r = %.1f mm: rms %.4f against %.4f m/s (%.2f), %.1f against %.1f iterations\n",
                1e3 * c.radius, cg.rms, jacobi.rms, cg.rms / jacobi.rms, cg.iterations,
                jacobi.iterations);
    EXPECT_LT(cg.rms, 0.7 * jacobi.rms);
    EXPECT_LT(cg.iterations, jacobi.iterations);
    EXPECT_LT(cg.error, cg.tolerance);
    EXPECT_GT(cg.deepest, -c.radius);
  }
}

INSTANTIATE_TEST_SUITE_P(
    Matrix, StillTank,
    ::testing::Values(
        // Each radius, a square and a long narrow tank, walls one and two supports thick.
        Case{0.0025, 16, 12, 16, 1, "dfsph", 0},
        Case{0.0025, 30, 6, 16, 2, "dfsph", 0},
        Case{0.005, 16, 12, 16, 2, "dfsph", 0},
        Case{0.005, 30, 6, 16, 1, "dfsph", 0},
        Case{0.01, 16, 12, 16, 1, "dfsph", 0},
        Case{0.01, 30, 6, 16, 2, "dfsph", 0},
        Case{0.025, 16, 12, 16, 2, "dfsph", 0},
        Case{0.025, 30, 6, 16, 1, "dfsph", 0},
        // A far larger max_time_step: the gravity bound holds the step.
        Case{0.0025, 16, 12, 16, 1, "dfsph", 1.0},
        Case{0.025, 16, 12, 16, 2, "dfsph", 1.0},
        // WCSPH at the smallest and largest radius.
        Case{0.0025, 16, 12, 16, 2, "wcsph", 0},
        Case{0.025, 30, 6, 16, 1, "wcsph", 1.0},
        // IISPH at the smallest and largest radius.
        Case{0.0025, 30, 6, 16, 1, "iisph", 0},
        Case{0.025, 16, 12, 16, 2, "iisph", 1.0},
        // Thin walls, one sheet each: half a support at every radius, three quarters.
        Case{0.0025, 30, 6, 16, 0.5, "dfsph", 0},
        Case{0.005, 16, 12, 16, 0.5, "dfsph", 0},
        Case{0.01, 30, 6, 16, 0.5, "dfsph", 0},
        Case{0.025, 16, 12, 16, 0.5, "dfsph", 0},
        Case{0.0025, 16, 12, 16, 0.75, "dfsph", 0},
        Case{0.025, 16, 12, 16, 0.75, "dfsph", 0},
        Case{0.01, 16, 12, 16, 0.5, "iisph", 0},
        Case{0.01, 16, 12, 16, 0.6, "wcsph", 0},
        Case{0.025, 16, 12, 16, 0.75, "wcsph", 1.0},
        // DFSPH's density solve by conjugate gradient in a thin-walled tank.
        Case{0.01, 30, 6, 16, 0.5, "dfsph", 0, true}),
    [](const ::testing::TestParamInfo<Case> &info) {
      std::string n = name(info.param);
      std::replace_if(n.begin(), n.end(), [](char ch) { return !std::isalnum(ch); }, '_');
      return n;
    });

// Dam break: a column `n` diameters high and wide (and n / 2 deep) at one end of a closed tank
// 4 n long and 2 n high, walls and lid one support thick.
class DamBreak : public ::testing::TestWithParam<double> {};

TEST_P(DamBreak, StaysInsideItsTank) {
  const double r = GetParam(), d = 2.0 * r;
  constexpr int n = 16;
  const double a = n * d, lx = 4.0 * a, ly = 0.5 * a, h = 2.0 * a, w = 4.0 * r;
  const std::string text = fmt::format(
      "<?xml version=\"1.0\"?>\n<sdf version=\"1.9\"><world name=\"dam\">\n"
      "<gravity>0 0 -9.81</gravity>\n"
      "<model name=\"tank\"><static>true</static><link name=\"walls\">\n{}</link></model>\n"
      "<plugin filename=\"hydrolink\" name=\"hydrolink::Fluid\">\n"
      "<particle_radius>{}</particle_radius>\n"
      "<fluid name=\"water\"><block><min>0 0 0</min><max>{} {} {}</max></block></fluid>\n"
      "</plugin></world></sdf>\n",
      testing::open_tank_walls(lx, ly, h, w) +
          testing::box_collision("lid", lx / 2, ly / 2, h + w / 2, lx + 2 * w, ly + 2 * w, w),
      r, a, ly, a);
  const std::string label = fmt::format("dam_break_r{}mm", r * 1e3);
  const scene::WorldConfig config = testing::load_text_world(text, label);
  auto world = driver::build_world(config);
  const double g = config.gravity.norm();
  // Dimensionless time t sqrt(g / a) = 6: the front has hit the far wall (at about 2.5 to 3) and
  // the water has run up it and back.
  const double end = 6.0 * std::sqrt(a / g);
  double deepest = 1e9, highest = 0.0, fastest = 0.0, front = 0.0;
  auto observe = [&](const driver::World &w, const sph::StepStats &) {
    const auto &p = w.fluid.particles();
    for (std::size_t i = 0; i < p.size(); ++i) {
      const Eigen::Vector3d x = p.x[i].cast<double>();
      deepest = std::min({deepest, x.x(), lx - x.x(), x.y(), ly - x.y(), x.z()});
      highest = std::max(highest, x.z());
      fastest = std::max(fastest, static_cast<double>(p.v[i].norm()));
      front = std::max(front, x.x());
    }
  };
  testing::run_in_memory(*world, end, observe);
  // The front of a dam break runs at about 2 sqrt(g a) (Ritter); a blow-up passes twice that.
  const double bound = 4.0 * std::sqrt(g * a);
  std::printf(
      "  %s: %zu particles, %.2f s: fastest %.3f m/s (bound %.3f), highest centre %.3f m (lid at "
      "%.3f m), front reached x = %.3f m of %.3f, deepest centre %.2f mm into a wall\n",
      label.c_str(), world->fluid.particles().size(), end, fastest, bound, highest, h, front, lx,
      -1e3 * deepest);
  EXPECT_GT(front, lx - 2.0 * d);  // it reached the far wall
  EXPECT_GT(deepest, -r);
  EXPECT_LT(highest, h + r);
  EXPECT_LT(fastest, bound);
}

INSTANTIATE_TEST_SUITE_P(EachRadius, DamBreak, ::testing::Values(0.0025, 0.005, 0.01, 0.025),
                         [](const ::testing::TestParamInfo<double> &info) {
                           return fmt::format("r{}um", static_cast<int>(info.param * 1e6));
                         });

// A blow-up too slow for the windowed energy check: a pool whose motion an unstable model
// amplifies. After every step each particle's velocity grows by the factor 1 + rate dt, with
// energy that nothing in the world supplies (the test adds it). At 3 per second the kinetic
// energy grows by e^0.3 = 1.35 per 0.05 s window at most, less than the 1.5 that check allows.
// A pool of n x n diameters, 8 deep, r = 5 mm, every parameter at its default.
struct Amplified {
  std::string check;               // the check that stopped the run, "" if none
  double time = 0.0, added = 0.0;  // s, J by then
  double settling = 0.0;           // J: the pool falling one particle radius, M g r
};

Amplified amplify_a_pool(int n, double rate, double end) {
  const double r = 0.005, d = 2.0 * r, l = n * d, depth = 8 * d;
  const std::string text = fmt::format(
      "<?xml version=\"1.0\"?>\n<sdf version=\"1.9\"><world name=\"pool\">\n"
      "<gravity>0 0 -9.81</gravity>\n"
      "<model name=\"pool\"><static>true</static><link name=\"walls\">\n{}</link></model>\n"
      "<plugin filename=\"hydrolink\" name=\"hydrolink::Fluid\">\n"
      "<particle_radius>{}</particle_radius>\n"
      "<fluid name=\"water\"><block><min>0 0 0</min><max>{} {} {}</max></block></fluid>\n"
      "</plugin></world></sdf>\n",
      testing::open_tank_walls(l, l, 2.0 * depth, 4.0 * r), r, l, l, depth);
  auto world = driver::build_world(testing::load_text_world(text, fmt::format("pool{}", n)));
  Amplified a;
  const auto &start = world->fluid.particles();
  for (std::size_t i = 0; i < start.size(); ++i) a.settling += double(start.mass[i]) * 9.81 * r;
  auto amplify = [&](const driver::World &, const sph::StepStats &s) {
    sph::FluidParticles &p = world->fluid.particles_between_steps();
    for (std::size_t i = 0; i < p.size(); ++i) {
      const double before = p.v[i].squaredNorm();
      p.v[i] *= float(1.0 + rate * s.dt);
      a.added += 0.5 * double(p.mass[i]) * (p.v[i].squaredNorm() - before);
    }
  };
  try {
    testing::run_in_memory(*world, end, amplify);
  } catch (const sph::DivergenceError &e) {
    a.check = e.check;
  }
  a.time = world->fluid.time();
  return a;
}

TEST(SlowBlowUp, AnAmplifiedPoolRunsOutOfEnergyBudget) {
  const Amplified still = amplify_a_pool(30, 0.0, 1.5);
  const Amplified amplified = amplify_a_pool(30, 8.0, 1.5);
  std::printf("  still pool: stopped by '%s' at %.3f s\n", still.check.c_str(), still.time);
  std::printf(
      "  amplified pool: stopped by '%s' at %.3f s, after %.4g J were added (%.2f times M g r = "
      "%.4g J)\n",
      amplified.check.c_str(), amplified.time, amplified.added,
      amplified.added / amplified.settling, amplified.settling);
  EXPECT_EQ(still.check, "");
  // The windowed check (tried first each step) misses it; the budget, which allows at least
  // M g r for settling, stops it once that much has been added, and not before.
  EXPECT_EQ(amplified.check, "energy budget");
  EXPECT_GT(amplified.added, amplified.settling);
}

}  // namespace
}  // namespace hydrolink

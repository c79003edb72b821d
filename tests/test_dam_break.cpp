// Martin & Moyce (1952) dam break: the surge front along the floor against the experiment in
// tests/data/dam_break_surge_front.csv (its source in its header), within 10 % at every point
// with T <= 3, for DFSPH and IISPH, and for DFSPH with no-slip walls.
#include "validation_support.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <vector>

namespace hydrolink {
namespace {

struct Point {
  double T, Z;
};

std::vector<Point> experiment() {
  std::ifstream in(std::string(HYDROLINK_SOURCE_DIR) + "/tests/data/dam_break_surge_front.csv");
  EXPECT_TRUE(in) << "missing tests/data/dam_break_surge_front.csv";
  std::vector<Point> points;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#' || line[0] == 'T') continue;
    std::istringstream row(line);
    Point p;
    char comma;
    if (row >> p.T >> comma >> p.Z) points.push_back(p);
  }
  return points;
}

double interpolate(const std::vector<Point> &curve, double T) {
  for (std::size_t k = 1; k < curve.size(); ++k)
    if (curve[k].T >= T) {
      const double s = (T - curve[k - 1].T) / (curve[k].T - curve[k - 1].T);
      return curve[k - 1].Z + s * (curve[k].Z - curve[k - 1].Z);
    }
  return curve.back().Z;
}

// `label` names the printout and the CSV; `wall_friction` is the plugin's <wall_friction>.
void expect_front_follows_martin_moyce(const char *solver, const char *label,
                                       const char *wall_friction = "plain") {
  scene::WorldConfig config = testing::test_world("martin_moyce.sdf");
  config.parameters.set("solver", solver);
  config.parameters.set("wall_friction", wall_friction);
  const double a = config.fluids[0].blocks[0].max.x() - config.fluids[0].blocks[0].min.x();
  const double back_wall = config.fluids[0].blocks[0].min.x();
  const double time_scale = std::sqrt(2.0 * config.gravity.norm() / a);  // T = t sqrt(2 g / a)
  const double r = config.particle_radius();
  auto world = driver::build_world(config);

  std::vector<Point> simulated{{0.0, 1.0}};
  auto observe = [&](const driver::World &w, const sph::StepStats &) {
    float front = -1e30f;
    for (const auto &x : w.fluid.particles().x) front = std::max(front, x.x());
    simulated.push_back({w.fluid.time() * time_scale, (front + r - back_wall) / a});
  };
  testing::run_in_memory(*world, 3.2 / time_scale, observe);

  std::ofstream csv(std::string("dam_break_front_") + label + ".csv");
  csv << "T,Z\n";
  for (const Point &p : simulated) csv << p.T << "," << p.Z << "\n";
  int checked = 0;
  for (const Point &e : experiment()) {
    if (e.T > 3.0) continue;
    const double z = interpolate(simulated, e.T);
    std::printf("  %s, T = %.3f: front Z = %.3f, experiment %.3f, error %+.1f %%\n", label, e.T,
                z, e.Z, 100.0 * (z - e.Z) / e.Z);
    EXPECT_NEAR(z, e.Z, 0.1 * e.Z) << "T = " << e.T;
    ++checked;
  }
  EXPECT_GE(checked, 4);
}

TEST(DamBreak, SurgeFrontFollowsMartinMoyce) {
  expect_front_follows_martin_moyce("dfsph", "dfsph");
}

TEST(DamBreak, IisphSurgeFrontFollowsMartinMoyce) {
  expect_front_follows_martin_moyce("iisph", "iisph");
}

// No-slip walls at water's own viscosity: the walls' stress is far too small at this resolution
// to slow the front (docs/validation.md, "Dam break"), which stays within the same bound.
TEST(DamBreak, NoSlipSurgeFrontFollowsMartinMoyce) {
  expect_front_follows_martin_moyce("dfsph", "dfsph_no_slip", "no_slip");
}

}  // namespace
}  // namespace hydrolink

// The micropolar vorticity (sph/forces/vorticity.hpp): in rigid rotation the particles' angular
// velocity relaxes to the rotation's rate, with no net force on the fluid (the symmetric curl
// keeps the pair forces equal and opposite), a spinning tank keeps its mechanical energy bounded
// by what it started with, and a vortex viscosity too strong for the fluid is capped so that a
// dam break holds together.
#include "body_worlds.hpp"
#include "hydrolink/sph/forces/vorticity.hpp"
#include "hydrolink/sph/material.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

namespace hydrolink {
namespace {

const sph::Vorticity &vorticity_stage(const driver::World &world) {
  for (const auto &f : world.fluid.forces())
    if (const auto *v = dynamic_cast<const sph::Vorticity *>(f.get())) return *v;
  throw std::logic_error("no vorticity stage");
}

// Sets the fluid spinning rigidly at `rate` (rad/s) about the vertical axis through `centre`.
void spin(driver::World &world, double rate, const Eigen::Vector3d &centre) {
  sph::FluidParticles &p = world.fluid.particles_between_steps();
  const Eigen::Vector3f axis = Eigen::Vector3f::UnitZ() * static_cast<float>(rate);
  for (std::size_t i = 0; i < p.size(); ++i) p.v[i] = axis.cross(p.x[i] - centre.cast<float>());
}

// A cube of 16^3 particles of r = 5 mm in zero gravity spinning at 0.2 rad/s about z, slowly: a
// free fluid holds no tension, and its centrifugal spreading (as the rate squared) must stay far
// below a particle spacing, or the spread lattice's curl reads low. omega relaxes as
// exp(-2 nu_t t / Theta): with nu_t = 1e-4 m^2/s and Theta = 0.1 (2r)^2 the time constant is
// 0.05 s, and after 0.3 s (six of them) the particles more than one kernel support inside the
// cube, whose curl sees a full neighbourhood, turn at the rotation's rate within 3 % (the
// lattice's kernel sums are exact to about 1 %). The fluid's total momentum stays zero up to
// float round-off.
TEST(Vorticity, RigidRotationSpinsTheParticlesAtItsRate) {
  const double r = 0.005, side = 32 * r, rate = 0.2;
  auto world = driver::build_world(testing::load_text_world(
      fmt::format("<?xml version=\"1.0\"?>\n<sdf version=\"1.9\"><world name=\"spin\">"
                  "<gravity>0 0 0</gravity>"
                  "<plugin filename=\"hydrolink\" name=\"hydrolink::Fluid\">"
                  "<particle_radius>{0}</particle_radius>"
                  "<fluid name=\"water\"><vorticity>1e-4</vorticity>"
                  "<block><min>0 0 0</min><max>{1} {1} {1}</max></block></fluid>"
                  "</plugin></world></sdf>",
                  r, side),
      "spin"));
  const Eigen::Vector3d centre = Eigen::Vector3d::Constant(side / 2);
  spin(*world, rate, centre);
  const auto &p = world->fluid.particles();
  const double mass = testing::fluid_mass(p);
  double worst_momentum = 0.0;
  testing::run_in_memory(*world, 0.3, [&](const driver::World &, const sph::StepStats &) {
    worst_momentum = std::max(worst_momentum, testing::fluid_momentum(p).norm());
  });
  const sph::Vorticity &stage = vorticity_stage(*world);
  // The cube's centre of mass stays put (no net force), so the inner region is measured there.
  const double inner = side / 2 - 4 * r - 2 * r;
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  int count = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Eigen::Vector3d d = p.x[i].cast<double>() - centre;
    if (d.cwiseAbs().maxCoeff() > inner) continue;
    sum += stage.omega(i).cast<double>();
    ++count;
  }
  const Eigen::Vector3d mean = sum / count;
  const double scale = mass * rate * side / 2;
  std::printf(
      "  %d inner particles: mean omega (%.4f, %.4f, %.4f) rad/s against (0, 0, %.1f); largest "
      "|P| %.2e N s of M Omega L/2 = %.3g N s\n",
      count, mean.x(), mean.y(), mean.z(), rate, worst_momentum, scale);
  ASSERT_GT(count, 100);
  EXPECT_NEAR(mean.z(), rate, 0.03 * rate);
  EXPECT_LT(std::hypot(mean.x(), mean.y()), 0.03 * rate);
  EXPECT_LT(worst_momentum, 1e-5 * scale);
}

struct SpinDown {
  double worst_gain;       // J: the most the mechanical energy ever rose above its start
  double kinetic_ratio;    // kinetic energy at the end over at the start
  double initial_kinetic;  // J
};

// The tank of body_worlds.hpp, 8 cm of water at r = 5 mm set spinning at 3 rad/s about its
// centre, run for 1 s with the water's vorticity `nu_t`.
SpinDown spin_down(double nu_t) {
  testing::TankSpec tank;
  tank.fluids = fmt::format(
      "<fluid name=\"water\"><vorticity>{}</vorticity><block><min>0 0 0</min>"
      "<max>{} {} {}</max></block></fluid>",
      nu_t, tank.side, tank.side, tank.depth);
  auto world = driver::build_world(testing::load_text_world(testing::tank_world(tank, ""), "tank"));
  spin(*world, 3.0, {tank.side / 2, tank.side / 2, 0.0});
  const auto energy = [](const driver::World &w, double &kinetic) {
    const auto &p = w.fluid.particles();
    kinetic = 0.0;
    double potential = 0.0;
    for (std::size_t i = 0; i < p.size(); ++i) {
      kinetic += 0.5 * p.mass[i] * p.v[i].squaredNorm();
      potential -= p.mass[i] * w.config.gravity.dot(p.x[i].cast<double>());
    }
    return kinetic + potential;
  };
  SpinDown out{0.0, 0.0, 0.0};
  const double start = energy(*world, out.initial_kinetic);
  double kinetic = 0.0;
  testing::run_in_memory(*world, 1.0, [&](const driver::World &w, const sph::StepStats &) {
    out.worst_gain = std::max(out.worst_gain, energy(w, kinetic) - start);
  });
  out.kinetic_ratio = kinetic / out.initial_kinetic;
  return out;
}

// A spinning tank has no energy source: gravity only trades the surface's rise for the spin.
// The vorticity stage feeds rotation back into the flow from what the particles store, but below
// twice the fluid's effective viscosity it cannot create energy: the mechanical energy never
// rises above its start by more than the pressure solve's compression noise (1 % of the spin's
// energy). What it changes is printed: the kinetic energy left after 1 s.
TEST(Vorticity, SpinningTankKeepsItsEnergyBounded) {
  const SpinDown off = spin_down(0.0);
  std::printf(
      "  without vorticity: %.3f of the spin's %.4f J left after 1 s, largest gain %.2e J\n",
      off.kinetic_ratio, off.initial_kinetic, off.worst_gain);
  for (const double nu_t : {1e-5, 1e-4}) {
    const SpinDown on = spin_down(nu_t);
    std::printf("  nu_t = %.0e m^2/s: %.3f left, largest gain %.2e J\n", nu_t, on.kinetic_ratio,
                on.worst_gain);
    EXPECT_LT(on.worst_gain, 0.01 * on.initial_kinetic);
  }
  EXPECT_LT(off.worst_gain, 0.01 * off.initial_kinetic);
}

// A vortex viscosity far above what the fluid dissipates feeds the flow until it blows up: the
// Martin & Moyce dam break at r = 2.3 mm diverged at nu_t = 1e-3 m^2/s before the cap, its kinetic
// energy rising by 0.08 J, two thirds of the column's potential energy, in 0.03 s. Capped at the
// fluid's viscosity plus XSPH's, nu_t = 1e-2 runs it to its end. The model still feeds vortical
// motion (that is its purpose; without the stage the mechanical energy never rises above its
// start): the gain stays below 5 % of the column's potential energy, the front's share of a
// dam break that holds together rather than a blow-up's.
TEST(Vorticity, TooStrongIsCappedAndTheDamBreakHoldsTogether) {
  scene::WorldConfig config = testing::test_world("martin_moyce.sdf");
  config.fluids.at(0).material.set(sph::kVorticity.name, 1e-2);
  auto world = driver::build_world(config);
  const auto mechanical = [](const driver::World &w, double &potential) {
    const auto &p = w.fluid.particles();
    double kinetic = 0.0;
    potential = 0.0;
    for (std::size_t i = 0; i < p.size(); ++i) {
      kinetic += 0.5 * p.mass[i] * p.v[i].squaredNorm();
      potential -= p.mass[i] * w.config.gravity.dot(p.x[i].cast<double>());
    }
    return kinetic + potential;
  };
  double potential = 0.0;
  const double start = mechanical(*world, potential), column = potential;
  double gain = -1e9;
  testing::run_in_memory(*world, 0.18, [&](const driver::World &w, const sph::StepStats &) {
    gain = std::max(gain, mechanical(w, potential) - start);
  });
  std::printf(
      "  %s; ran to t = %.3f s, mechanical energy at most %+.3g J from its start (the "
      "column's potential energy %.4g J)\n",
      vorticity_stage(*world).describe().c_str(), world->fluid.time(), gain, column);
  EXPECT_NEAR(world->fluid.time(), 0.18, 1e-9);
  EXPECT_LT(gain, 0.05 * column);
}

}  // namespace
}  // namespace hydrolink

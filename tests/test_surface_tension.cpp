// The surface tension force (sph/forces/surface_tension.hpp) against droplet physics in zero
// gravity: a prolate drop oscillates at Rayleigh's frequency, a cube of water becomes a sphere,
// a resting drop holds Laplace's pressure, and the fluid's momentum is kept.
#include "body_worlds.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <vector>

namespace hydrolink {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kWaterSigma = 0.0728;  // N/m

// One fluid of surface tension sigma and viscosity nu filling `shape` (a <shape> or <block>),
// under `gravity`.
std::string drop_world(double r, double sigma, double nu, const std::string &shape,
                       const std::string &gravity = "0 0 0") {
  return fmt::format(
      "<?xml version=\"1.0\"?>\n<sdf version=\"1.9\">\n  <world name=\"drop\">\n"
      "    <gravity>{}</gravity>\n"
      "    <plugin filename=\"hydrolink\" name=\"hydrolink::Fluid\">\n"
      "      <particle_radius>{}</particle_radius>\n"
      "      <fluid name=\"water\"><viscosity>{}</viscosity><surface_tension>{}</surface_tension>"
      "{}</fluid>\n"
      "    </plugin>\n  </world>\n</sdf>\n",
      gravity, r, nu, sigma, shape);
}

// A drop of volume 4/3 pi R^3 stretched by `stretch` along z at constant volume.
std::string ellipsoid(double R, double stretch) {
  const double a = R / std::sqrt(stretch);
  return fmt::format(
      "<shape><pose>0 0 0 0 0 0</pose><geometry><ellipsoid><radii>{0} {0} {1}</radii>"
      "</ellipsoid></geometry></shape>",
      a, R * stretch);
}

Eigen::Vector3d centre_of_mass(const sph::FluidParticles &p) {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  double mass = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    sum += double(p.mass[i]) * p.x[i].cast<double>();
    mass += p.mass[i];
  }
  return sum / mass;
}

// The drop's radius from its particles' rest volumes.
double volume_radius(const sph::FluidParticles &p) {
  double volume = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) volume += p.mass[i] / p.rest_density[i];
  return std::cbrt(0.75 * volume / kPi);
}

// The l = 2 deformation <z^2> - (<x^2> + <y^2>) / 2 about the centre of mass, m^2.
double deformation(const sph::FluidParticles &p) {
  const Eigen::Vector3d c = centre_of_mass(p);
  Eigen::Vector3d second = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < p.size(); ++i) second += (p.x[i].cast<double>() - c).cwiseAbs2();
  second /= double(p.size());
  return second.z() - 0.5 * (second.x() + second.y());
}

struct Oscillation {
  double omega, damping;  // rad/s, 1/s
};

// The least-squares fit of A(t) = exp(-g t) (a cos w t + b sin w t) + c, over a grid of w
// around `guess` and of g, with a, b, c solved for each.
Oscillation fit_oscillation(const std::vector<double> &t, const std::vector<double> &A,
                            double guess) {
  Oscillation best{0.0, 0.0};
  double best_residual = INFINITY;
  for (double w = 0.5 * guess; w <= 1.5 * guess; w += 0.002 * guess)
    for (double g = 0.0; g <= 20.0; g += 0.25) {
      Eigen::MatrixXd M(t.size(), 3);
      for (std::size_t k = 0; k < t.size(); ++k)
        M.row(k) << std::exp(-g * t[k]) * std::cos(w * t[k]),
            std::exp(-g * t[k]) * std::sin(w * t[k]), 1.0;
      const Eigen::VectorX<double> a = Eigen::Map<const Eigen::VectorXd>(A.data(), A.size());
      const Eigen::VectorXd c = M.colPivHouseholderQr().solve(a);
      const double residual = (M * c - a).squaredNorm();
      if (residual < best_residual) best_residual = residual, best = {w, g};
    }
  return best;
}

// Rayleigh (1879): the l = 2 mode of a free drop, omega^2 = 8 sigma / (rho R^3). The issue asks
// for the period within 10 %, at two resolutions for water and for a second sigma. The drop
// starts 1.2 times as long as it is wide, cut from the lattice; nu is raised to the capillary
// floor (water's 1e-6 m^2/s is below it), which damps the mode at 5 nu / R^2, 1.4-2.9 1/s here,
// and shifts its frequency by under 1 %.
TEST(SurfaceTension, ProlateDropOscillatesAtRayleighsFrequency) {
  const double R = 0.01;
  const struct {
    double r, sigma, seconds;
  } cases[] = {
      {0.0005, kWaterSigma, 0.6}, {0.00035, kWaterSigma, 0.6}, {0.0005, 0.5 * kWaterSigma, 0.8}};
  for (const auto &c : cases) {
    auto world = driver::build_world(
        testing::load_text_world(drop_world(c.r, c.sigma, 1e-6, ellipsoid(R, 1.2)), "drop"));
    const double drop_radius = volume_radius(world->fluid.particles());
    std::vector<double> t{0.0}, A{deformation(world->fluid.particles())};
    testing::run_in_memory(*world, c.seconds, [&](const driver::World &w, const sph::StepStats &) {
      t.push_back(w.fluid.time());
      A.push_back(deformation(w.fluid.particles()));
    });
    const double rayleigh = std::sqrt(8.0 * c.sigma / (1000.0 * std::pow(drop_radius, 3)));
    const Oscillation o = fit_oscillation(t, A, rayleigh);
    std::printf(
        "  r = %.2f mm, sigma %.4f N/m, R = %.2f mm: period %.4f s (Rayleigh %.4f s, %+.1f %%), "
        "damping %.2f 1/s\n",
        1e3 * c.r, c.sigma, 1e3 * drop_radius, 2.0 * kPi / o.omega, 2.0 * kPi / rayleigh,
        100.0 * (rayleigh / o.omega - 1.0), o.damping);
    EXPECT_NEAR(2.0 * kPi / o.omega, 2.0 * kPi / rayleigh, 0.1 * 2.0 * kPi / rayleigh);
    if (&c != &cases[0]) continue;
    // For docs/plot_rayleigh_drop.sh: the deformation against Rayleigh's mode with Lamb's
    // damping 5 nu / R^2, neither fitted.
    const double lamb =
        5.0 * world->fluid.model().materials[0].viscosity / (drop_radius * drop_radius);
    std::FILE *csv = std::fopen("rayleigh_drop.csv", "w");
    ASSERT_NE(csv, nullptr);
    std::fprintf(csv, "t,deformation,rayleigh\n");
    for (std::size_t k = 0; k < t.size(); ++k)
      std::fprintf(csv, "%.5f,%.5f,%.5f\n", t[k], A[k] / A[0],
                   std::exp(-lamb * t[k]) * std::cos(rayleigh * t[k]));
    std::fclose(csv);
  }
}

// A 12 mm cube of water becomes a sphere: the largest over the smallest radius of its surface
// below 1.05 (the bound), its volume within 1 %. The surface's radius in a direction is
// the outermost particle centre within it plus r.
TEST(SurfaceTension, CubeBecomesASphere) {
  const double r = 0.0005, L = 0.012;
  auto world = driver::build_world(testing::load_text_world(
      drop_world(r, kWaterSigma, 1e-6,
                 fmt::format("<block><min>{0} {0} {0}</min><max>{1} {1} {1}</max></block>",
                             -0.5 * L, 0.5 * L)),
      "cube"));
  const auto volume = [](const sph::FluidParticles &p) {
    double v = 0.0;
    for (std::size_t i = 0; i < p.size(); ++i) v += p.mass[i] / p.density[i];
    return v;
  };
  const double start_volume = volume(world->fluid.particles());
  testing::run_in_memory(*world, 0.6, {});
  const sph::FluidParticles &p = world->fluid.particles();
  // Directions spread evenly over the sphere (a Fibonacci lattice), each particle in the
  // nearest one.
  constexpr int kDirections = 300;
  std::vector<Eigen::Vector3d> directions;
  for (int k = 0; k < kDirections; ++k) {
    const double z = 1.0 - 2.0 * (k + 0.5) / kDirections, phi = kPi * (1.0 + std::sqrt(5.0)) * k;
    const double s = std::sqrt(1.0 - z * z);
    directions.emplace_back(s * std::cos(phi), s * std::sin(phi), z);
  }
  const Eigen::Vector3d c = centre_of_mass(p);
  std::vector<double> outermost(kDirections, 0.0);
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Eigen::Vector3d x = p.x[i].cast<double>() - c;
    int nearest = 0;
    for (int k = 1; k < kDirections; ++k)
      if (x.dot(directions[k]) > x.dot(directions[nearest])) nearest = k;
    outermost[nearest] = std::max(outermost[nearest], x.norm());
  }
  const auto [smallest, largest] = std::minmax_element(outermost.begin(), outermost.end());
  const double asphericity = (*largest + r) / (*smallest + r);
  const double volume_change = volume(p) / start_volume - 1.0;
  std::printf("  after 0.6 s: surface radius %.3f-%.3f mm, asphericity %.4f, volume %+.3f %%\n",
              1e3 * (*smallest + r), 1e3 * (*largest + r), asphericity, 100.0 * volume_change);
  EXPECT_LT(asphericity, 1.05);
  EXPECT_LT(std::abs(volume_change), 0.01);
}

// Laplace: a resting drop's inner pressure is 2 sigma / R. The mean pressure of the particles
// within R / 2 of the centre, averaged from 0.2 to 0.5 s (the drop starts cut from the
// lattice), within 10 %: the surface sits a radius beyond the outermost centres only on
// average, which is r / R = 5 % of the curvature at r = 0.5 mm (at r = 0.7 mm the pressure reads
// +9.9 %).
TEST(SurfaceTension, RestingDropHoldsLaplacesPressure) {
  const double R = 0.01;
  for (const double r : {0.0005, 0.00035}) {
    auto world = driver::build_world(
        testing::load_text_world(drop_world(r, kWaterSigma, 1e-6, ellipsoid(R, 1.0)), "drop"));
    const double drop_radius = volume_radius(world->fluid.particles());
    double sum = 0.0;
    int samples = 0;
    testing::run_in_memory(*world, 0.5, [&](const driver::World &w, const sph::StepStats &) {
      if (w.fluid.time() < 0.2) return;
      const sph::FluidParticles &p = w.fluid.particles();
      const Eigen::Vector3d c = centre_of_mass(p);
      double pressure = 0.0;
      int inner = 0;
      for (std::size_t i = 0; i < p.size(); ++i)
        if ((p.x[i].cast<double>() - c).norm() < 0.5 * drop_radius)
          pressure += p.pressure[i], ++inner;
      sum += pressure / inner;
      ++samples;
    });
    const double laplace = 2.0 * kWaterSigma / drop_radius, measured = sum / samples;
    std::printf("  r = %.2f mm: inner pressure %.3f Pa, Laplace %.3f Pa (%+.1f %%)\n", 1e3 * r,
                measured, laplace, 100.0 * (measured / laplace - 1.0));
    EXPECT_NEAR(measured, laplace, 0.1 * laplace);
  }
}

// Newton's third law: the force keeps the fluid's momentum. In zero gravity a drop released
// out of round stays where it is, however it sloshes; under gravity its momentum is m g t (its
// position follows the integrator's steps, not g t^2 / 2 exactly). Both to round-off of the
// sums over 4 000 particles (1e-6 relative).
TEST(SurfaceTension, KeepsMomentumInZeroGravityAndInFreeFall) {
  const double r = 0.0005, R = 0.01, seconds = 0.2;
  for (const double g : {0.0, 9.81}) {
    auto world = driver::build_world(testing::load_text_world(
        drop_world(r, kWaterSigma, 1e-6, ellipsoid(R, 1.2), fmt::format("0 0 {}", -g)), "drop"));
    const Eigen::Vector3d start = centre_of_mass(world->fluid.particles());
    double speed = 0.0;  // the fastest particle: the motion the drop's own forces make
    testing::run_in_memory(*world, seconds, [&](const driver::World &w, const sph::StepStats &) {
      const sph::FluidParticles &p = w.fluid.particles();
      for (std::size_t i = 0; i < p.size(); ++i) speed = std::max(speed, double(p.v[i].norm()));
    });
    const sph::FluidParticles &p = world->fluid.particles();
    const Eigen::Vector3d momentum = testing::fluid_momentum(p);
    const double mass = testing::fluid_mass(p);
    const double t = world->fluid.time();
    const Eigen::Vector3d expected_velocity(0.0, 0.0, -g * t);
    const Eigen::Vector3d drift = centre_of_mass(p) - start;
    const double velocity_error = (momentum / mass - expected_velocity).norm();
    std::printf(
        "  g = %.2f: fastest particle %.3f m/s; centre of mass moved %.3e m, its velocity off "
        "g t by %.2e m/s\n",
        g, speed, drift.norm(), velocity_error);
    EXPECT_GT(speed, 0.01);  // the drop does move
    EXPECT_LT(velocity_error, 1e-6 * std::max(1.0, g * t));
    if (g == 0.0) {
      EXPECT_LT(drift.norm(), 1e-6 * R);
    }
  }
}

}  // namespace
}  // namespace hydrolink

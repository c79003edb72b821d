// Elastic solids (sph/elastic/) against beam theory and elasticity: a clamped cantilever's sag
// under its weight (Euler-Bernoulli) at two resolutions and two Young's moduli, its first
// bending frequency and amplitude, the Poisson contraction of a hanging bar, and momentum.
#include "hydrolink/sph/elastic/elastic_solids.hpp"
#include "hydrolink/sph/elastic/solid_material.hpp"

#include <gtest/gtest.h>
#include <Eigen/Geometry>

#include <cmath>
#include <cstdio>
#include <numbers>

namespace hydrolink::sph {
namespace {

constexpr double kG = 9.81;

struct Bar {
  Eigen::Vector3i cells{40, 4, 4};  // particles along x, y, z
  double spacing = 0.005;
  double young = 5e6, poisson = 0.3, density = 1000.0, damping = 0.0, grid_damping = 0.0,
         step_dissipation = 0.0;
  int held_layers = 2;  // the first layers along x are clamped
  Vec3 velocity = Vec3::Zero();

  double length() const { return (cells.x() - held_layers) * spacing; }  // free length, m
  double thickness() const { return cells.z() * spacing; }
};

// A bar on the lattice, from x = -held_layers spacing; its clamped part at x < 0.
ElasticSolids make_bar(const Bar &bar) {
  std::vector<Vec3> rest;
  std::vector<std::uint8_t> held;
  const double d = bar.spacing;
  for (int i = 0; i < bar.cells.x(); ++i)
    for (int j = 0; j < bar.cells.y(); ++j)
      for (int k = 0; k < bar.cells.z(); ++k) {
        rest.emplace_back((i - bar.held_layers + 0.5) * d, (j + 0.5) * d, (k + 0.5) * d);
        held.push_back(i < bar.held_layers);
      }
  const ElasticSolids::Body body{
      "bar",       0,   rest.size(), bar.density,      bar.young,           bar.poisson,
      bar.damping, 0.1, 1e-6,        bar.grid_damping, bar.step_dissipation};
  const std::vector<Vec3> velocity(rest.size(), bar.velocity);
  return ElasticSolids({body}, rest, velocity, held, d, CubicKernel(static_cast<float>(2.0 * d)));
}

// Mean displacement along z of the last layer's particles.
double tip_deflection(const ElasticSolids &s) {
  const double tip = s.rest().back().x();
  double sum = 0.0;
  int n = 0;
  for (std::size_t i = 0; i < s.size(); ++i)
    if (s.rest()[i].x() > tip - 1e-9) {
      sum += s.x()[i].z() - s.rest()[i].z();
      ++n;
    }
  return sum / n;
}

// Euler-Bernoulli: a cantilever under its weight q = rho g A sags q L^4 / (8 E I) at its tip,
// and bends first at f1 = 1.875^2 / (2 pi L^2) sqrt(E I / (rho A)); I / A = t^2 / 12.
double euler_bernoulli_sag(const Bar &b) {
  return -1.5 * b.density * kG * std::pow(b.length(), 4) /
         (b.young * b.thickness() * b.thickness());
}
double first_bending_frequency(const Bar &b) {
  return 1.875 * 1.875 / (2.0 * std::numbers::pi * b.length() * b.length()) *
         std::sqrt(b.young * b.thickness() * b.thickness() / (12.0 * b.density));
}

// A beam 6 and 8 particles thick (0.02 m), 10 times as long, 3 and 4 wide: the sag after the
// swing has died out (damped at twice the first mode's angular frequency, critical) within 10 %
// of Euler-Bernoulli.
TEST(Elastic, CantileverSagsAsEulerBernoulli) {
  for (const int layers : {6, 8})
    for (const double young : {5e6, 2e7}) {
      Bar bar;
      bar.spacing = 0.02 / layers;
      bar.held_layers = layers / 2;
      bar.cells = {10 * layers + bar.held_layers, layers / 2, layers};
      bar.young = young;
      bar.damping = 4.0 * std::numbers::pi * first_bending_frequency(bar);
      ElasticSolids s = make_bar(bar);
      const double dt = 5e-3;  // the trapezoidal rule is stable at any step
      for (double t = 0.0; t < 16.0 / bar.damping; t += dt) s.step(dt, Vec3(0, 0, -kG));
      const double sag = tip_deflection(s), expected = euler_bernoulli_sag(bar);
      std::printf(
          "%d particles thick, E %.3g Pa: tip sag %.4g mm, Euler-Bernoulli %.4g mm "
          "(%+.1f %%), %d CG iterations in the last step\n",
          layers, young, 1e3 * sag, 1e3 * expected, 100.0 * (sag / expected - 1.0),
          s.stats().iterations);
      EXPECT_NEAR(sag / expected, 1.0, 0.10);
    }
}

struct Swing {
  double frequency, expected;  // Hz: measured, Euler-Bernoulli
  double first, last;          // m: the tip's swing in the first and the last period
  double drift, swing_energy;  // J
};

// Released straight, a beam 4 particles thick swings about its sagged shape, 10 periods at 100
// steps a period.
Swing swing(Bar bar) {
  bar.cells = {42, 2, 4};
  ElasticSolids s = make_bar(bar);
  const auto energy = [&] {
    return s.elastic_energy() + s.kinetic_energy() + s.gravity_energy(Vec3(0, 0, -kG));
  };
  const double start = energy();
  const double f1 = first_bending_frequency(bar), dt = 1.0 / (100.0 * f1);
  std::vector<double> upward, peaks;  // times of upward crossings of the mean sag; swing sizes
  const double mean = euler_bernoulli_sag(bar);
  double previous = 0.0, low = 0.0, high = -1.0, most_elastic = 0.0;
  for (double t = 0.0; t < 10.5 / f1; t += dt) {
    s.step(dt, Vec3(0, 0, -kG));
    const double z = tip_deflection(s);
    most_elastic = std::max(most_elastic, s.elastic_energy());
    low = std::min(low, z), high = std::max(high, z);
    if (previous < mean && z >= mean) {
      upward.push_back(t);
      peaks.push_back(high - low);
      low = 0.0, high = -1.0;
    }
    previous = z;
  }
  EXPECT_GE(upward.size(), 9u);
  if (upward.size() < 9) return {};
  const double f = (upward.size() - 1) / (upward.back() - upward.front());
  std::printf(
      "grid damping %.2g, step dissipation %.2g: first bending frequency %.4g Hz, Euler-Bernoulli "
      "%.4g Hz (%+.1f %%); "
      "swing %.4g mm in the first period, %.4g mm in the last\n",
      bar.grid_damping, bar.step_dissipation, f, f1, 100.0 * (f / f1 - 1.0), 1e3 * peaks[1],
      1e3 * peaks.back());
  // A spring released at its unloaded length under gravity swings down to twice its sag, where
  // it holds 2 k sag^2, four times the swing's energy k sag^2 / 2.
  const Swing out{f, f1, peaks[1], peaks.back(), energy() - start, 0.25 * most_elastic};
  std::printf("energy drift over 10 periods %.3g J, %.2f %% of the swing's %.3g J\n", out.drift,
              100.0 * out.drift / out.swing_energy, out.swing_energy);
  return out;
}

// Without damping: at the first bending frequency within 10 %, its swing neither growing nor
// shrinking by more than 2 % over 10 periods, and its energy (elastic, kinetic and in gravity)
// kept within 5 % of the swing's (the trapezoidal rule's error at 100 steps a period).
TEST(Elastic, CantileverSwingsAtItsFirstBendingFrequency) {
  const Swing s = swing(Bar{});
  EXPECT_LT(std::abs(s.drift), 0.05 * s.swing_energy);
  EXPECT_NEAR(s.frequency / s.expected, 1.0, 0.10);
  EXPECT_LE(s.last, 1.02 * s.first);
  EXPECT_GE(s.last, 0.98 * s.first);
}

// With the default grid damping and step dissipation, which are there for the particle-scale
// vibrations, the bending (resolved by 40 particles along, 4 across, and 100 steps a period)
// keeps its frequency and loses less than 25 % of its swing over 10 periods: a damping ratio
// below 0.5 %, a tenth of rubber's own (2 to 5 %). It loses 18 %, 3 % of it to the grid
// damping.
TEST(Elastic, DefaultDampingSparesTheBending) {
  Bar bar;
  bar.grid_damping = kGridDamping.fallback;
  bar.step_dissipation = kStepDissipation.fallback;
  const Swing s = swing(bar);
  EXPECT_NEAR(s.frequency / s.expected, 1.0, 0.10);
  EXPECT_LE(s.last, s.first);
  EXPECT_GE(s.last, 0.75 * s.first);
}

// A bar hanging from its clamped top stretches under its weight, eps_x = rho g (L - x) / E, and
// narrows by eps_y = eps_z = -nu eps_x: measured between two cross-sections away from the clamp
// and the free end, nu within 10 %; at nu = 0.49, stretched by 4 %, its volume there changes by
// less than 1 %.
TEST(Elastic, HangingBarContractsByThePoissonRatio) {
  for (const double poisson : {0.3, 0.49}) {
    Bar bar;
    bar.cells = {30, 4, 4};
    bar.poisson = poisson;
    bar.young = 2e4;      // soft, so the stretch is a few per cent
    bar.damping = 100.0;  // about twice the first axial mode's angular frequency
    ElasticSolids s = make_bar(bar);
    for (int k = 0; k < 100; ++k) s.step(5e-3, Vec3(kG, 0, 0));
    // A cross-section's mean x, width and height, by the particles at x0 at rest.
    const auto section = [&](double x0) {
      Eigen::AlignedBox3d box;
      double x = 0.0;
      int n = 0;
      for (std::size_t i = 0; i < s.size(); ++i)
        if (std::abs(s.rest()[i].x() - x0) < 1e-9) {
          x += s.x()[i].x(), ++n;
          box.extend(s.x()[i]);
        }
      return Vec3(x / n, box.sizes().y(), box.sizes().z());
    };
    const double d = bar.spacing, x1 = 6.5 * d, x2 = 14.5 * d;
    const Vec3 a = section(x1), b = section(x2);
    const double rest_width = (bar.cells.y() - 1) * d;
    const double stretch = (b.x() - a.x()) / (x2 - x1) - 1.0;
    const double narrowing = 0.25 * (a.y() + a.z() + b.y() + b.z()) / rest_width - 1.0;
    const double volume = (1.0 + stretch) * std::pow(1.0 + narrowing, 2) - 1.0;
    std::printf(
        "nu %.2f: stretch %.4f, width strain %.5f, measured nu %.4f, volume change "
        "%+.3f %% (linear elasticity: %+.3f %%)\n",
        poisson, stretch, narrowing, -narrowing / stretch, 100.0 * volume,
        100.0 * (1.0 - 2.0 * poisson) * stretch);
    EXPECT_NEAR(-narrowing / stretch / poisson, 1.0, 0.10);
    if (poisson > 0.45) {
      EXPECT_LT(std::abs(volume), 0.01);
    }
  }
}

// A free solid (nothing held) set spinning and stretching falls as a whole: its momentum grows
// by M g t (the internal forces sum to zero, up to the solve's tolerance).
TEST(Elastic, MomentumOfAFreeSolidGrowsByItsWeight) {
  Bar bar;
  bar.cells = {8, 6, 5};
  bar.held_layers = 0;
  ElasticSolids s = make_bar(bar);
  std::vector<Vec3> x(s.x().begin(), s.x().end()), v(s.size());
  for (std::size_t i = 0; i < s.size(); ++i)  // a spin about z and a stretch along x
    v[i] = Vec3(-x[i].y() + 5.0 * x[i].x(), x[i].x(), 0.0);
  s.restore(x, v);
  const auto momentum = [&] {
    Vec3 p = Vec3::Zero();
    for (std::size_t i = 0; i < s.size(); ++i) p += s.mass(i) * s.v()[i];
    return p;
  };
  double mass = 0.0;
  for (std::size_t i = 0; i < s.size(); ++i) mass += s.mass(i);
  const Vec3 start = momentum(), g(0, 0, -kG);
  const double dt = 1e-3;
  for (int k = 0; k < 200; ++k) s.step(dt, g);
  const Vec3 error = momentum() - (start + mass * g * 200 * dt);
  std::printf("momentum error after 0.2 s: %.3g kg m/s, against M g t = %.3g kg m/s\n",
              error.norm(), mass * kG * 0.2);
  EXPECT_LT(error.norm(), 1e-5 * mass * kG * 0.2);
}

// A box tilted against the lattice (5 x 3 x 2 cm, turned by 0.3 rad about x and 0.2 rad about
// y, centred at (-0.06, 0.01, 0.12) m on a 6 mm lattice through the origin) has jagged corners,
// particles with few neighbours; it falls freely, at the default damping: after 0.3 s every
// particle moves at g t within 1 %, its elastic energy below 1e-9 J. (With a weaker
// regularisation of the least-squares fits, 1e-9, those corners held 0.8 J after 0.3 s, and the
// same box in a world blew up within 0.04 s.)
TEST(Elastic, TiltedBoxFallsFreely) {
  const double d = 0.006;
  const Eigen::Matrix3d turn =
      (Eigen::AngleAxisd(0.2, Vec3::UnitY()) * Eigen::AngleAxisd(0.3, Vec3::UnitX()))
          .toRotationMatrix();
  const Vec3 half(0.025, 0.015, 0.01), centre(-0.06, 0.01, 0.12);
  std::vector<Vec3> rest;
  for (int i = -20; i <= 0; ++i)
    for (int j = -10; j <= 10; ++j)
      for (int k = 10; k <= 30; ++k) {
        const Vec3 x = d * Vec3(i + 0.5, j + 0.5, k + 0.5);
        if (((turn.transpose() * (x - centre)).cwiseAbs() - half).maxCoeff() < 0.0)
          rest.push_back(x);
      }
  ElasticSolids::Body body{"box", 0, rest.size(), 1000.0, 2e7, 0.3, 0.0, 0.1, 1e-6};
  body.grid_damping = kGridDamping.fallback;
  body.step_dissipation = kStepDissipation.fallback;
  const std::vector<Vec3> velocity(rest.size(), Vec3::Zero());
  ElasticSolids s({body}, rest, velocity, std::vector<std::uint8_t>(rest.size(), 0), d,
                  CubicKernel(static_cast<float>(2.0 * d)));
  const double dt = 2.5e-3;
  for (int k = 0; k < 120; ++k) s.step(dt, Vec3(0, 0, -kG));
  double slowest = 1e9, fastest = 0.0;
  for (const Vec3 &v : s.v())
    slowest = std::min(slowest, v.norm()), fastest = std::max(fastest, v.norm());
  std::printf(
      "%zu particles after 0.3 s: speeds %.5f to %.5f m/s against g t = %.5f m/s, "
      "elastic energy %.3g J\n",
      s.size(), slowest, fastest, kG * 0.3, s.elastic_energy());
  EXPECT_NEAR(slowest, kG * 0.3, 0.01 * kG * 0.3);
  EXPECT_NEAR(fastest, kG * 0.3, 0.01 * kG * 0.3);
  EXPECT_LT(s.elastic_energy(), 1e-9);
}

}  // namespace
}  // namespace hydrolink::sph

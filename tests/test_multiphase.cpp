// Two fluids of different density (500 and 1000 kg/m^3) in one tank, the light one first below
// the heavy one: they must swap and layer, the heavier below, with an interface flat within one
// particle diameter after settling (the number-density formulation of sph/mass_ratio.hpp),
// for every pressure solver. Measured at the end (end_time below):
//   - the interface: over columns 2 d wide, the top of the heavy fluid (its highest particle
//     centre); its spread between the columns' 10th and 90th percentiles is at most d, and its
//     median is within d of where the heavy fluid's volume puts it;
//   - the order: under 1 % of the heavy fluid above the interface + d, under 5 % of the light
//     fluid below the interface - d, not counting the floor layer (below). Light particles
//     caught singly in the heavy fluid rise slowly: DFSPH and IISPH keep 1-1.5 %, WCSPH 3-3.5 %
//     at 6 s, 2.2 % at 10 s.
// The mass-density sums this replaced left the same interface 12 mm rough (10th to 90th
// percentile, DFSPH; docs/validation.md).
// Printed, not asserted: how much of the light fluid stays as a film one particle thick on the
// floor, under the heavy fluid. Such a film is below what SPH resolves (a particle rises only by
// trading places with the heavy particle above it), so it stays where the light fluid started.
#include "body_worlds.hpp"

#include "hydrolink/sph/solvers/registry.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <map>

namespace hydrolink {
namespace {

constexpr double kRadius = 0.0025, kDiameter = 2.0 * kRadius;
constexpr double kSide = 0.06, kLayer = 0.03;  // m: tank width, each fluid's initial depth
constexpr double kLight = 500.0, kHeavy = 1000.0;

// DFSPH and IISPH swap the fluids by 1.5 s; WCSPH starts the swap later, near 2 s, and is
// through by 5 s.
double end_time(const std::string &solver) { return solver == "wcsph" ? 6.0 : 4.0; }

std::string inverted_layers(const std::string &solver) {
  const double w = 0.02, h = 2.0 * kLayer + 0.04;
  return fmt::format(
      "<?xml version=\"1.0\"?>\n<sdf version=\"1.9\"><world name=\"layers\">\n"
      "<gravity>0 0 -9.81</gravity>\n"
      "<model name=\"tank\"><static>true</static><link name=\"walls\">\n{}"
      "</link></model>\n"
      "<plugin filename=\"hydrolink\" name=\"hydrolink::Fluid\">\n"
      "<particle_radius>{}</particle_radius><solver>{}</solver>\n"
      "<fluid name=\"light\"><density>{}</density>"
      "<block><min>0 0 0</min><max>{} {} {}</max></block></fluid>\n"
      "<fluid name=\"heavy\"><density>{}</density>"
      "<block><min>0 0 {}</min><max>{} {} {}</max></block></fluid>\n"
      "</plugin></world></sdf>\n",
      testing::open_tank_walls(kSide, kSide, h, w), kRadius, solver, kLight, kSide,
      kSide, kLayer, kHeavy, kLayer, kSide, kSide, 2.0 * kLayer);
}

double percentile(std::vector<double> v, double q) {
  std::sort(v.begin(), v.end());
  return v[static_cast<std::size_t>(q * static_cast<double>(v.size() - 1) + 0.5)];
}

enum Phase : std::uint8_t { kLightPhase, kHeavyPhase };

struct Layers {
  std::vector<double> tops;  // of the heavy fluid, per column
  double interface = 0.0, spread = 0.0, range = 0.0;
  std::size_t count[2] = {0, 0};
  std::size_t floor_film = 0, heavy_above = 0, light_below = 0;
};

Layers measure(const sph::FluidParticles &p) {
  Layers l;
  std::map<std::pair<int, int>, double> tops;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Vec3f &x = p.x[i];
    ++l.count[p.phase[i]];
    if (p.phase[i] == kLightPhase) {
      l.floor_film += x.z() < kDiameter;
      continue;
    }
    const std::pair column{static_cast<int>(x.x() / (2.0 * kDiameter)),
                           static_cast<int>(x.y() / (2.0 * kDiameter))};
    auto [it, fresh] = tops.try_emplace(column, x.z());
    if (!fresh) it->second = std::max(it->second, static_cast<double>(x.z()));
  }
  for (const auto &[c, z] : tops) l.tops.push_back(z);
  l.interface = percentile(l.tops, 0.5);
  l.spread = percentile(l.tops, 0.9) - percentile(l.tops, 0.1);
  l.range = *std::max_element(l.tops.begin(), l.tops.end()) -
            *std::min_element(l.tops.begin(), l.tops.end());
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double z = p.x[i].z();
    if (p.phase[i] == kHeavyPhase) l.heavy_above += z > l.interface + kDiameter;
    if (p.phase[i] == kLightPhase) l.light_below += z < l.interface - kDiameter && z >= kDiameter;
  }
  return l;
}

class Multiphase : public ::testing::TestWithParam<std::string> {};

TEST_P(Multiphase, InvertedLayersSwapAndSettleFlat) {
  auto world = driver::build_world(
      testing::load_text_world(inverted_layers(GetParam()), "multiphase_" + GetParam()));
  const double until = end_time(GetParam());
  testing::run_in_memory(*world, until, {});  // throws if it diverges
  const Layers l = measure(world->fluid.particles());
  // The heavy fluid's volume over the tank, lifted by the film under it; its top particle
  // centres sit a radius below that.
  const double film =
      static_cast<double>(l.floor_film) * kDiameter * kDiameter * kDiameter / (kSide * kSide);
  const double expected = kLayer + film - kRadius;
  std::printf(
      "  %s at %.0f s: interface at %.2f mm (expected %.2f), 10-90 %% spread %.2f mm, min-max "
      "%.2f mm over %zu columns; heavy above %zu of %zu, light below %zu of %zu, light film on "
      "the floor %zu (%.1f %%)\n",
      GetParam().c_str(), until, 1e3 * l.interface, 1e3 * expected, 1e3 * l.spread, 1e3 * l.range,
      l.tops.size(), l.heavy_above, l.count[kHeavyPhase], l.light_below, l.count[kLightPhase],
      l.floor_film,
      100.0 * static_cast<double>(l.floor_film) / static_cast<double>(l.count[kLightPhase]));
  EXPECT_LE(l.spread, kDiameter);
  EXPECT_NEAR(l.interface, expected, kDiameter);
  EXPECT_LE(static_cast<double>(l.heavy_above), 0.01 * static_cast<double>(l.count[kHeavyPhase]));
  EXPECT_LE(static_cast<double>(l.light_below), 0.05 * static_cast<double>(l.count[kLightPhase]));
}

std::vector<std::string> solvers() {
  std::vector<std::string> out;
  for (std::string_view name : sph::pressure_solver_names()) out.emplace_back(name);
  return out;
}

INSTANTIATE_TEST_SUITE_P(EverySolver, Multiphase, ::testing::ValuesIn(solvers()),
                         [](const auto &info) { return info.param; });

}  // namespace
}  // namespace hydrolink
